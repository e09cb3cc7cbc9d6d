#include "CommandLine.h"

#include <stdexcept>
#include <string>

namespace kneesim::host {

std::string usage() {
  return R"(kneesim - knee joint mechanics simulator (OpenSim-compatible models)

usage: kneesim COMMAND [ARGUMENTS] [OPTIONS]

commands:
  run SETUP.xml        run a tool setup: ForwardTool, InverseKinematicsTool (OpenSim's XML),
                       JointMechanicsTool, ... (the setup's root element names the tool)
  inspect MODEL.osim   list bodies, joints, coordinates, total mass, forces, and
                       skipped or unknown types
  tool TYPE KEY=VALUE  run a tool set up on the command line (properties as in its XML)
  joint-mechanics KEY=VALUE ...
                       the same as tool JointMechanicsTool: pose a model from a coordinates
                       file and record contact and force outputs (+ VTP pressure maps), e.g.
                       kneesim joint-mechanics model_file=M.osim coordinates_file=q.sto
  gait-cycle EXTERNAL_LOADS.xml MARKERS.trc [FOOT_BODY [HEEL [SACRUM,...]]]
                       one foot's first gait cycle from its force plates (heel strike at 20 N)
                       and markers (Zeni 2008), as initial_time=, final_time=, toe_off= lines;
                       defaults calcn_r R_Heel R_Psis,L_Psis
  knee-report RESULTS [--measured FORCES.csv] [--fluoroscopy KINEMATICS.sto] [--cycle T0 T1]
              [--toe-off T] [--body-weight N | --mass KG | --model MODEL.osim] [--contact NAME]
              [--out DIR] [--title TEXT]
                       a knee co-simulation's outputs and report: from RESULTS (a folder holding
                       one NAME_forces.sto, as CMCTool writes it, or that file) writes
                       OUT/tibiofemoral_forces.csv (time,medial_N,lateral_N,total_N: compression
                       on the tibial insert along the tibia's long axis) and OUT/knee_report.html
                       (forces over % gait cycle against the implant's, RMS [BW], R^2, peaks,
                       pressure maps at the peaks, ligament forces, secondary kinematics against
                       fluoroscopy, tracking errors, excitations); OUT defaults to RESULTS' folder,
                       the cycle to the results' time span, toe-off to 62 % of it
  batch BATCH.xml      run a batch study (a <BatchTool> setup; kneesim run BATCH.xml does the same):
                       every case not finished before, on -j N worker processes, then
                       summary.csv and report.html in its results directory
    --case K           run case K alone, in this process (skipped if finished before)
    --gather           only gather summary.csv and the report from the case folders (a metric added
                       to the setup after a case ran is measured then from that case's results)
    --no-resume        rerun every case (default --resume: skip finished cases)
    --retry-failed     rerun the failed cases too
    -j N               worker processes (default: the setup's workers, else the cores)
    --slurm [--dry-run]  one Slurm array task per unfinished case, then a job that gathers;
                       --dry-run prints the two job scripts. Resources (override the setup's
                       slurm_*): --partition P --time T --cpus-per-task N --mem M
                       --max-concurrent N --sbatch-option --account=X (repeatable)
    --mpi              under mpirun -np N: rank 0 hands out the cases, N-1 ranks run them
  segment SETUP.xml    segment cartilage from an MR image and key-slice points (a SegmentationTool
                       setup: meshes, thickness maps, thickness_summary.csv); built with imaging
  segment --pick IMAGE [--out PAGE.html] [--series UID]
                       write a self-contained HTML page (no server) showing the image's sagittal
                       slices, where clicks record three points per key slice and cartilage
                       (anterior start, bone centre, posterior end) and a button saves them as
                       a points file (physical LPS mm); IMAGE: a DICOM folder, .nii(.gz), .nrrd, .mha
  mr-model SEGMENT_SETUP.xml OUT_FOLDER [--into MODEL.osim] [--femoral-mesh NAME] [--tibial-mesh NAME]
           [--flexion-end DEG] [--flexion-step DEG] [--passive PASSIVE_SETUP.xml]
                       from an MR image to a knee model: segment (the setup's points must cover the
                       femoral and tibial cartilage), place the segmented cartilage and its thickness
                       maps in the generated knee (or MODEL.osim) by the femoral condyles' knee frame,
                       write OUT_FOLDER/mr_knee.osim and run its passive flexion (default 0-90 deg)
  list-types [TYPE]    list every registered component type and its plugin; with TYPE, its
                       properties (types, allowed values, defaults, units) and sockets
  --version            print the version
  --help               print this help

options:
  --plugin PATH        load a plugin library (repeatable)
  --skip-type TAG      leave out components of this XML type (repeatable)
  --integrator NAME    override the setup's integrator (run and tool): RungeKuttaMerson,
                       CPodes or CVODE
  --results-dir DIR    write every output there instead of the setup's results_directory
                       (and, for inverse kinematics, its output_motion_file)
  --broadphase KIND    contact ray queries on cpu, gpu or auto (overrides the models' <broadphase>)
  --threads N          evaluate a state's independent parts (the contacts, the ligaments' and muscles'
                       paths, the muscles' state derivatives) on N threads (default 1); the same results
  --no-default-plugins do not load the plugins shipped with kneesim
  --quiet              print errors only

Plugins are also found in the folders of KNEESIM_PLUGIN_PATH (colon-separated).
)";
}

CommandLine parseCommandLine(int argc, char** argv) {
  CommandLine cl;
  // A whole number >= lowest, for --case and -j.
  auto count = [](const std::string& text, const std::string& flag, int lowest) {
    std::size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || n < lowest)
      throw std::invalid_argument(flag + " needs a whole number >= " + std::to_string(lowest) + ", got '" + text + "'");
    return n;
  };
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") cl.command = "help";
    else if (a == "--version") cl.command = "version";
    else if (a == "--plugin") cl.plugins.push_back(value(i, a));
    else if (a == "--skip-type") cl.skipTypes.push_back(value(i, a));
    else if (a == "--integrator") cl.integrator = value(i, a);
    else if (a == "--results-dir") cl.resultsDirectory = value(i, a);
    else if (a == "--broadphase") cl.broadphase = value(i, a);
    else if (a == "--threads") cl.threads = count(value(i, a), a, 1);
    else if (a == "--no-default-plugins") cl.noDefaultPlugins = true;
    else if (a == "--quiet") cl.quiet = true;
    else if (a == "--case") cl.caseIndex = count(value(i, a), a, 0);
    else if (a == "--gather") cl.gather = true;
    else if (a == "--resume") cl.resume = true;
    else if (a == "--no-resume") cl.resume = false;
    else if (a == "--retry-failed") cl.retryFailed = true;
    else if (a == "-j" || a == "--jobs") cl.jobs = count(value(i, a), a, 1);
    else if (a.rfind("-j", 0) == 0 && a.size() > 2 && a[2] != '-') cl.jobs = count(a.substr(2), "-j", 1);
    else if (a == "--slurm") cl.slurm = true;
    else if (a == "--mpi") cl.mpi = true;
    else if (a == "--dry-run") cl.dryRun = true;
    else if (a == "--partition" || a == "--time" || a == "--cpus-per-task" || a == "--mem" || a == "--max-concurrent" ||
             a == "--sbatch-option")
      cl.slurmFlags.emplace_back(a, value(i, a));
    else if (a.rfind("--", 0) == 0 && (cl.command == "segment" || cl.command == "knee-report" || cl.command == "mr-model")) cl.arguments.push_back(a);  // their own options
    else if (a.rfind("--", 0) == 0) throw std::invalid_argument("unknown option " + a + " (see kneesim --help)");
    else if (cl.command.empty()) cl.command = a;
    else cl.arguments.push_back(a);
  }
  return cl;  // command "" when none was given: main prints the usage and exits 2
}

}  // namespace kneesim::host

// examples/dm_gait_cmc/run_trial.sh (issue 17): its arguments, the trial's bad files, and that the results up to a
// failed step stay on disk. The script runs a stand-in kneesim (written below: it answers gait-cycle with a cycle,
// writes the files IK, CMC and the forces tool would, and fails where a case asks), so every case takes
// milliseconds; the real pipeline on DM og1 is examples/dm_gait_cmc/README.md's example, not a test.
#include "BadInputCase.h"
#include "TestSupport.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using kneesim::test::BadInputCase;
namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(KNEESIM_SOURCE_DIR) + "/examples/dm_gait_cmc/run_trial.sh";

// The stand-in: logs each call to calls.txt beside it; FAKE_CYCLE="T0 TF" is what gait-cycle prints; FAKE_CMC_EXIT
// the CMC run's status (it writes two state rows first); FAKE_KNEE_REPORT set: it has `knee-report` (helper H4's).
const std::string kFakeKneesim = R"SH(#!/usr/bin/env bash
here="$(cd "$(dirname "$0")" && pwd)"
echo "$*" >> "$here/calls.txt"
field() { sed -n "s:.*<$1>\(.*\)</$1>.*:\1:p" "$2" | head -1; }
case "$1" in
  gait-cycle) read -r a b <<< "${FAKE_CYCLE:-1.0 1.4}"; printf '# fake\ninitial_time=%s\nfinal_time=%s\ntoe_off=1.2\n' "$a" "$b" ;;
  list-types) exit 0 ;;
  --help) [ -z "${FAKE_KNEE_REPORT:-}" ] || echo "  knee-report RESULTS ..." ;;
  knee-report)
    while [ $# -gt 0 ]; do [ "$1" = --out ] && out="$2"; shift; done
    printf 'time,medial_N,lateral_N,total_N\n1,4,5,9\n' > "$out/tibiofemoral_forces.csv"; echo "<html/>" > "$out/knee_report.html" ;;
  run)
    out="$(field results_directory "$2")"
    if grep -q InverseKinematicsTool "$2"; then echo "time q" > "$out/$(field output_motion_file "$2")"; exit 0; fi
    name="$(sed -n 's:.*<CMCTool name="\([^"]*\)".*:\1:p' "$2")"
    printf 'States\nendheader\ntime\t/jointset/knee_r/knee_flex_r/value\n1.0\t0\n1.01\t0.1\n' > "$out/${name}_states.sto"
    [ "${FAKE_CMC_EXIT:-0}" = 0 ] || echo "kneesim: computed muscle control failed at t = 1.01 s: fake" >&2
    exit "${FAKE_CMC_EXIT:-0}" ;;
  tool)
    for a in "$@"; do case "$a" in results_directory=*) out="${a#*=}" ;; output_file=*) file="${a#*=}" ;; esac; done
    printf 'time,medial_N,lateral_N,total_N\n1,1,2,3\n' > "$out/$file" ;;
esac
)SH";

// A .trc with `markers` (tab-separated names), frames every 1/120 s from t0 to t1, every marker at 1 2 3.
std::string trc(const std::vector<std::string>& markers, double t0, double t1) {
  std::string names, axes, rows;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    names += "\t" + markers[i] + "\t\t";
    axes += "\tX" + std::to_string(i + 1) + "\tY" + std::to_string(i + 1) + "\tZ" + std::to_string(i + 1);
  }
  const int frames = static_cast<int>(std::lround((t1 - t0) * 120)) + 1;
  int frame = 1;
  for (; frame <= frames; ++frame) {
    rows += std::to_string(frame) + "\t" + std::to_string(t0 + (frame - 1) / 120.0);
    for (std::size_t i = 0; i < markers.size(); ++i) rows += "\t1\t2\t3";
    rows += "\n";
  }
  return "PathFileType\t4\t(X/Y/Z)\tT_new.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n120\t120\t" + std::to_string(frame - 1) + "\t" +
         std::to_string(markers.size()) + "\tmm\nFrame#\tTime" + names + "\n\t" + axes + "\n" + rows;
}

// DM.osim's markers that DM_Setup_IK.xml requires (all but the optional static-trial landmarks and the patellae).
std::vector<std::string> requiredMarkers() {
  return {"Sacral", "R_Asis", "R_Psis", "L_Asis", "L_Psis", "Sternum", "Xiphoid", "Thoracic", "Lumbar", "Neck", "R_Shoulder", "L_Shoulder",
          "R_Elbow", "R_Wrist", "R_Ulna", "R_Radius", "L_Elbow", "L_Wrist", "L_Ulna", "L_Radius", "R_Thigh_Superior", "R_Thigh_Inferior",
          "R_Thigh_Lateral", "R_Shank_Superior", "R_Shank_Inferior", "R_Shank_Lateral", "R_Toe", "R_ToeMedial", "R_ToeLateral",
          "R_Midfoot_Medial", "R_Midfoot_Lateral", "R_Midfoot_Superior", "R_Heel", "R_Hindfoot", "L_Thigh_Superior", "L_Thigh_Inferior",
          "L_Thigh_Lateral", "L_Shank_Superior", "L_Shank_Inferior", "L_Shank_Lateral", "L_Toe", "L_ToeMedial", "L_ToeLateral",
          "L_Midfoot_Medial", "L_Midfoot_Lateral", "L_Midfoot_Superior", "L_Heel", "L_Hindfoot"};
}

std::string grf(double t0, double t1) {
  std::string rows;
  const int n = static_cast<int>(std::lround((t1 - t0) * 100)) + 1;
  for (int i = 0; i < n; ++i) rows += std::to_string(t0 + i * 0.01) + "\t0\t700\t0\n";
  return "nColumns=4\nnRows=" + std::to_string(n) + "\nDataType=double\nversion=3\nendheader\ntime\tground_force_1_vx\tground_force_1_vy\tground_force_1_vz\n" + rows;
}

const std::string kLoads = "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\"><ExternalLoads><objects/>\n<datafile>T_grf.sto</datafile>\n"
                           "</ExternalLoads></OpenSimDocument>\n";

// The files of one trial "T" in trial/, a model and its reserves, and the stand-in kneesim.
std::vector<std::pair<std::string, std::string>> trial(const std::string& trcText, const std::string& grfText, bool withLoads = true) {
  std::vector<std::pair<std::string, std::string>> files{{"trial/T_new.trc", trcText}, {"trial/T_grf.sto", grfText}, {"model/DM.osim", "<OpenSimDocument/>"},
                                                         {"model/DM_reserve_actuators.xml", "<OpenSimDocument/>"}, {"fake_kneesim", kFakeKneesim}};
  if (withLoads) files.emplace_back("trial/T_external_loads.xml", kLoads);
  return files;
}

// The script with the stand-in (made executable first), in the case's folder; `env` adds variables. The runner
// execs this and appends the arguments, so a small shell takes them as "$@".
std::string script(const std::string& env = "") {
  return "sh -c 'chmod +x fake_kneesim && exec env KNEESIM=./fake_kneesim " + env + " bash " + kScript + " \"$@\"' sh";
}
const std::string kArgs = "--model model/DM.osim trial T out";

}  // namespace

TEST_CASE("TheDMPipelineScriptAnswersBadArgumentsAndTrialsWithTheFileAndTheFix") {
  const auto good = trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 2.0));
  std::vector<std::string> lackingPelvis = requiredMarkers();
  lackingPelvis.erase(lackingPelvis.begin(), lackingPelvis.begin() + 3);  // Sacral, R_Asis, R_Psis
  const std::vector<std::pair<std::string, std::string>> noLoads = trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 2.0), false);
  const std::vector<BadInputCase> cases = {
      {"no arguments", good, "", 2, {"usage: ", "TRIAL_FOLDER TRIAL_NAME OUT_FOLDER"}},
      {"two arguments", good, "trial T", 2, {"usage: "}},
      {"an unknown option", good, "--fast " + kArgs, 2, {"unknown option --fast", "usage: "}},
      {"a mode that does not exist", good, "--mode free " + kArgs, 2, {"--mode must be 6dof, tracked or auto"}},
      {"only an initial time", good, "--initial-time 1 " + kArgs, 1, {"give both --initial-time and --final-time"}},
      {"a final time before the initial time", good, "--initial-time 1.2 --final-time 1.1 " + kArgs, 1, {"--final-time 1.1 is not after --initial-time 1.2"}},
      {"a duration that is not a number", good, "--duration short " + kArgs, 1, {"'short' is not a number of seconds"}},
      {"a negative duration", good, "--duration -0.05 " + kArgs, 1, {"--duration must be > 0 s"}},
      {"a trial folder that does not exist", good, "--model model/DM.osim nowhere T out", 1, {"nowhere: no such trial folder", "T_new.trc"}},
      {"a trial name whose files are not there", good, "--model model/DM.osim trial DM_ngait_og2 out", 1,
       {"trial/DM_ngait_og2_new.trc: no such file", "TRIAL_NAME_grf.sto"}, {}, {"out"}},
      {"a trial without its external loads", noLoads, kArgs, 1, {"trial/T_external_loads.xml: no such file"}},
      {"a marker file given that is not there", good, "--trc trial/T.trc " + kArgs, 1, {"trial/T.trc: no such file (given as --trc)"}, {"== "}, {"out"}},
      {"a trial whose markers miss the model's names", trial(trc(lackingPelvis, 0.5, 2.0), grf(0.5, 2.0)), kArgs, 1,
       {"trial/T_new.trc lacks 3 of the model's markers", "Sacral R_Asis R_Psis", "line 4 of the .trc", "<apply>false</apply>", "--ik-setup"}, {"== inverse"},
       {"out/T_ik.mot"}},
      {"ground reactions that do not cover the times given", good, "--initial-time 1.0 --final-time 2.5 " + kArgs, 1,
       {"trial/T_grf.sto: the ground reactions cover 0.500000 to 2.000000 s, not the window 1.0 to 2.5 s", "--initial-time/--final-time within"},
       {"== inverse"}, {"out/T_ik.mot"}},
      {"ground reactions that end before the gait cycle found", trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 1.3)), kArgs, 1,
       {"the ground reactions cover 0.500000 to 1.300000 s, not the window 1.0 to 1.4 s"}, {"== inverse"}, {"out/T_ik.mot"}},
      {"markers that do not cover the times given", trial(trc(requiredMarkers(), 0.5, 1.2), grf(0.5, 2.0)), "--initial-time 1.0 --final-time 1.4 " + kArgs, 1,
       {"trial/T_new.trc: the markers cover 0.500000 to 1.200000 s, not the window 1.0 to 1.4 s"}, {"== inverse"}},
  };
  for (const auto& c : cases) kneesim::test::checkBadInput(c, script());
}

TEST_CASE("TheDMPipelineScriptRunsGaitCycleIKCMCAndTheForcesInOrder") {
  const std::string dir = kneesim::test::tempDirectory("dm_script_ok");
  for (const auto& [path, text] : trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 2.0))) {
    fs::create_directories(fs::path(dir + "/" + path).parent_path());
    kneesim::test::writeFile(dir + "/" + path, text);
  }
  const auto r = kneesim::test::runCommand(script(), "--duration 0.05 " + kArgs, dir);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.output, Catch::Contains("window: 1.0 to 1.05 s") && Catch::Contains("done: "));
  // The static-trial landmarks the trial lacks are dropped from the IK setup, with a note; the rest are kept.
  CHECK_THAT(r.output, Catch::Contains("no column for the static-trial marker(s) R_ShoulderAnterior"));
  const std::string ik = kneesim::test::readFileText(dir + "/out/T_Setup_IK.xml");
  // The IK spans the window 1.0-1.05 s and 0.25 s either side (run_trial.sh says why), within the markers (0.5-2.0 s).
  CHECK_THAT(ik, !Catch::Contains("\"R_Knee_Medial\"") && Catch::Contains("\"R_Heel\"") && Catch::Contains("<time_range>0.75 1.3</time_range>"));
  // Without the 6-dof mode (the stand-in's CMCTool has no prescribed_coordinates) the tracked variant runs.
  const std::string cmc = kneesim::test::readFileText(dir + "/out/T_Setup_CMC.xml");
  CHECK_THAT(cmc, Catch::Contains("DM_CMC_Tasks_without_6dof_mode.xml") && Catch::Contains("DM_left_patella_reserves.xml") &&
                      !Catch::Contains("<prescribed_coordinates>") && Catch::Contains("<final_time>1.05</final_time>"));
  const std::string calls = kneesim::test::readFileText(dir + "/calls.txt");
  const auto at = [&](const std::string& s) { return calls.find(s); };
  REQUIRE(at("gait-cycle") != std::string::npos);
  CHECK(at("gait-cycle") < at("T_Setup_IK.xml"));
  CHECK(at("T_Setup_IK.xml") < at("T_Setup_CMC.xml"));
  CHECK(at("T_Setup_CMC.xml") < at("tool TibiofemoralForcesTool"));
  CHECK(kneesim::test::readFileText(dir + "/out/tibiofemoral_forces.csv").rfind("time,medial_N,lateral_N,total_N\n", 0) == 0);
}

TEST_CASE("TheDMPipelineScriptKeepsTheResultsUpToAFailedCMCAndWritesTheirForces") {
  const std::string dir = kneesim::test::tempDirectory("dm_script_fail");
  for (const auto& [path, text] : trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 2.0))) {
    fs::create_directories(fs::path(dir + "/" + path).parent_path());
    kneesim::test::writeFile(dir + "/" + path, text);
  }
  const auto r = kneesim::test::runCommand(script("FAKE_CMC_EXIT=1"), "--mode 6dof " + kArgs, dir);
  INFO(r.output);
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.output, Catch::Contains("failed at t = 1.01 s") && Catch::Contains("computed muscle control failed") &&
                           Catch::Contains("results up to the failure are in") && Catch::Contains("tibiofemoral_forces.csv included"));
  CHECK(fs::exists(dir + "/out/T_ik.mot"));
  CHECK(fs::exists(dir + "/out/T_states.sto"));
  CHECK(fs::exists(dir + "/out/tibiofemoral_forces.csv"));
  CHECK(fs::exists(dir + "/out/pipeline_log.txt"));
  // --mode 6dof: the agreed properties (q_x: the thesis' and the knee's adduction, DM_Setup_CMC.xml says why) and the
  // thesis' four tasks.
  const std::string cmc = kneesim::test::readFileText(dir + "/out/T_Setup_CMC.xml");
  CHECK_THAT(cmc, Catch::Contains("<prescribed_coordinates>pelvis_*") && Catch::Contains("<zero_acceleration_coordinates>knee_add_r knee_tx_r knee_ty_r knee_tz_r pf_ty_r") &&
                      Catch::Contains("DM_CMC_Tasks.xml"));
}

TEST_CASE("TheDMPipelineScriptHandsTheOutputsToKneeReportWhereKneesimHasIt") {
  const std::string dir = kneesim::test::tempDirectory("dm_script_report");
  for (const auto& [path, text] : trial(trc(requiredMarkers(), 0.5, 2.0), grf(0.5, 2.0))) {
    fs::create_directories(fs::path(dir + "/" + path).parent_path());
    kneesim::test::writeFile(dir + "/" + path, text);
  }
  const auto r = kneesim::test::runCommand(script("FAKE_KNEE_REPORT=1"), "--duration 0.05 " + kArgs, dir);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  const std::string calls = kneesim::test::readFileText(dir + "/calls.txt");
  // The report spans the whole cycle (1.0 to 1.4 s, toe-off 1.2 s) though the window simulated is 0.05 s of it.
  CHECK_THAT(calls, Catch::Contains("knee-report ") && Catch::Contains("--cycle 1.0 1.4") && Catch::Contains("--toe-off 1.2") &&
                        Catch::Contains("--contact knee_contact"));
  CHECK_THAT(calls, !Catch::Contains("TibiofemoralForcesTool"));  // its csv is the one kept
  CHECK(kneesim::test::readFileText(dir + "/out/tibiofemoral_forces.csv") == "time,medial_N,lateral_N,total_N\n1,4,5,9\n");
}

TEST_CASE("TheDMPipelineScriptRunsATrialLackingAMarkerWithAnIKSetupThatLeavesItOut") {
  const std::string dir = kneesim::test::tempDirectory("dm_script_ik_setup");
  std::vector<std::string> noSacral = requiredMarkers();
  noSacral.erase(noSacral.begin());
  for (const auto& [path, text] : trial(trc(noSacral, 0.5, 2.0), grf(0.5, 2.0))) {
    fs::create_directories(fs::path(dir + "/" + path).parent_path());
    kneesim::test::writeFile(dir + "/" + path, text);
  }
  std::string ik = kneesim::test::readFileText(std::string(KNEESIM_SOURCE_DIR) + "/examples/dm_gait_cmc/DM_Setup_IK.xml");
  const std::string task = "<IKMarkerTask name=\"Sacral\"><apply>true</apply>";
  REQUIRE(ik.find(task) != std::string::npos);
  ik.replace(ik.find(task), task.size(), "<IKMarkerTask name=\"Sacral\"><apply>false</apply>");
  kneesim::test::writeFile(dir + "/my_ik.xml", ik);
  const auto refused = kneesim::test::runCommand(script(), kArgs, dir);
  CHECK(refused.exitCode == 1);
  CHECK_THAT(refused.output, Catch::Contains("lacks 1 of the model's markers") && Catch::Contains("--ik-setup COPY"));
  const auto r = kneesim::test::runCommand(script(), "--ik-setup my_ik.xml " + kArgs, dir);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK_THAT(kneesim::test::readFileText(dir + "/out/T_Setup_IK.xml"), Catch::Contains("<IKMarkerTask name=\"Sacral\"><apply>false</apply>"));
}

TEST_CASE("TheDMPipelineScriptReadsATrialWhoseFilesAndMarkersAreNamedOtherwise") {
  // JAM's naming (lenhart2015's overground_17.trc, _grf.mot, _ext_loads.xml; R.Heel, R.PSIS): the files by option,
  // the gait cycle from the markers given, and the tibiofemoral contact by name (examples/lenhart2015_gait_cmc).
  const std::string dir = kneesim::test::tempDirectory("dm_script_named_otherwise");
  std::string loads = kLoads;
  loads.replace(loads.find("T_grf.sto"), 9, "walk_grf.mot");
  const std::vector<std::pair<std::string, std::string>> files{{"data/walk.trc", trc(requiredMarkers(), 0.5, 2.0)}, {"data/walk_grf.mot", grf(0.5, 2.0)},
                                                               {"data/walk_ext_loads.xml", loads}, {"model/DM.osim", "<OpenSimDocument/>"},
                                                               {"model/DM_reserve_actuators.xml", "<OpenSimDocument/>"}, {"fake_kneesim", kFakeKneesim}};
  for (const auto& [path, text] : files) {
    fs::create_directories(fs::path(dir + "/" + path).parent_path());
    kneesim::test::writeFile(dir + "/" + path, text);
  }
  const auto r = kneesim::test::runCommand(script("FAKE_KNEE_REPORT=1"),
                                           "--duration 0.05 --trc data/walk.trc --grf data/walk_grf.mot --external-loads data/walk_ext_loads.xml "
                                           "--heel-marker R.Heel --pelvis-markers R.PSIS,L.PSIS --contact tf_contact --title \"walk\" --model model/DM.osim data walk out",
                                           dir);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.output, !Catch::Contains("not walk_grf.mot"));  // the loads read the ground reactions given
  const std::string calls = kneesim::test::readFileText(dir + "/calls.txt");
  CHECK_THAT(calls, Catch::Contains("gait-cycle " + fs::weakly_canonical(dir + "/data/walk_ext_loads.xml").string() + " " +
                                    fs::weakly_canonical(dir + "/data/walk.trc").string() + " calcn_r R.Heel R.PSIS,L.PSIS"));
  CHECK_THAT(calls, Catch::Contains("--contact tf_contact") && Catch::Contains("--title walk"));
  CHECK_THAT(kneesim::test::readFileText(dir + "/out/walk_Setup_IK.xml"), Catch::Contains("/data/walk.trc</marker_file>"));
  CHECK_THAT(kneesim::test::readFileText(dir + "/out/walk_Setup_CMC.xml"), Catch::Contains("/data/walk_ext_loads.xml</external_loads_file>"));
}

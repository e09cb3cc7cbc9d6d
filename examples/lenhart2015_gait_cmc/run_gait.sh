#!/usr/bin/env bash
# Lenhart et al. (2015)'s natural knee walking, trial overground_17 (issue 19's gait model for the thickness study;
# thesis ch. 6): the femoral cartilage grown on its subchondral bone, then the DM gait pipeline
# (examples/dm_gait_cmc/run_trial.sh: gait cycle, IK with the knee's secondary coordinates held, CMC with the knee
# free, the tibiofemoral forces and the report) on lenhart2015.osim and the trial's own files.
#
#   examples/lenhart2015_gait_cmc/run_gait.sh [run_trial.sh options] OUT_FOLDER
#
# writes into OUT_FOLDER: model/ (lenhart2015.osim with femur_cartilage on the grown mesh,
# examples/lenhart_femoral_cartilage), lenhart2015_Setup_IK_template.xml (examples/lenhart2015_ik's setup with the
# pipeline's fields) and everything run_trial.sh writes (overground_17_ik.mot, _Setup_CMC.xml, _states.sto, ...,
# tibiofemoral_forces.csv, knee_report.html). Options are run_trial.sh's (--duration D for a short test,
# --setups-only, --initial-time/--final-time, --skip-ik, ...). Why DM's CMC setup and tasks serve here: both models are
# JAM's knee (lenhart2015.osim is the model DM.osim was built from: the same coordinates, joints, ligament and
# contact types, and reserve names), and every choice DM_Setup_CMC.xml states is about that knee, not the implant,
# except where README.md beside this script says otherwise.
# Environment: KNEESIM (the executable, as run_trial.sh); KNEESIM_DATA (the shared data folder, default ../shared/data
# beside the project). Exit status: run_trial.sh's (0 success, 1 bad input or failed step, 2 usage).
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
fail() { echo "run_gait.sh: $*" >&2; exit 1; }
[ $# -ge 1 ] || { echo "usage: $(sed -n '7p' "${BASH_SOURCE[0]}" | sed 's/^#   //')" >&2; exit 2; }
out="${!#}" pass=("${@:1:$#-1}")
data="${KNEESIM_DATA:-$root/../shared/data}/lenhart2015"
[ -r "$data/lenhart2015.osim" ] || fail "$data/lenhart2015.osim: no such file (the lenhart2015 data set; set KNEESIM_DATA to the folder holding lenhart2015/)"
kneesim="${KNEESIM:-$root/build/bin/kneesim}"
[ -x "$kneesim" ] || fail "$kneesim: no kneesim executable (build it: cmake --build build --target kneesim, or set KNEESIM=PATH)"
mkdir -p "$out" || fail "$out: cannot create the output folder"
out="$(cd "$out" && pwd)"

# 1. The femoral cartilage (not public) grown on the femur's subchondral bone, and the model re-pointed at it.
"$kneesim" run "$root/examples/lenhart_femoral_cartilage/cartilage_setup.xml" --results-dir "$out/model" ||
  fail "the femoral cartilage could not be built (above)"

# 2. The IK setup of examples/lenhart2015_ik (JAM's marker tasks and weights) as a template of run_trial.sh.
template="$out/lenhart2015_Setup_IK_template.xml"
sed -e 's|<InverseKinematicsTool name="[^"]*">|<InverseKinematicsTool name="@NAME@">|; s|<model_file>[^<]*</model_file>|<model_file>@MODEL@</model_file>|' \
    -e 's|<marker_file>[^<]*</marker_file>|<marker_file>@TRC@</marker_file>|; s|<time_range>[^<]*</time_range>|<time_range>@IK_T0@ @IK_TF@</time_range>|' \
    -e 's|<output_motion_file>[^<]*</output_motion_file>|<output_motion_file>@NAME@_ik.mot</output_motion_file>|; s|<results_directory>[^<]*</results_directory>|<results_directory>@OUT@</results_directory>|' \
    "$root/examples/lenhart2015_ik/overground_17_Setup_IK.xml" > "$template" || fail "$template: cannot write it"
[ "$(grep -c '@[A-Z0-9_]*@' "$template")" -ge 6 ] || fail "$template: examples/lenhart2015_ik/overground_17_Setup_IK.xml no longer has the elements this script fills in"

# 3. The pipeline, with the trial's JAM file names and markers, and lenhart2015's tibiofemoral contact.
motion="$data/motion_data"
exec "$root/examples/dm_gait_cmc/run_trial.sh" --model "$out/model/lenhart2015.osim" --reserves "$data/lenhart2015_reserve_actuators.xml" \
  --ik-setup "$template" --trc "$motion/overground_17.trc" --grf "$motion/overground_17_grf.mot" --external-loads "$motion/overground_17_ext_loads.xml" \
  --heel-marker R.Heel --pelvis-markers R.PSIS,L.PSIS --contact tf_contact --title "lenhart2015 overground_17" \
  "${pass[@]}" "$motion" overground_17 "$out"

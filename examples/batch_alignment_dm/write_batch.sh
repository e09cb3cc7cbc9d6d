#!/usr/bin/env bash
# The thesis' alignment study (ch. 5, 5-2-6; issue 19) as one batch, for any Grand Challenge DM gait trial:
#
#   examples/batch_alignment_dm/write_batch.sh [options] TRIAL_FOLDER TRIAL_NAME BATCH_FOLDER
#   build/bin/kneesim batch BATCH_FOLDER/alignment_batch.xml -j 2      (or: kneesim run BATCH_FOLDER/alignment_batch.xml)
#
# writes into BATCH_FOLDER:
#   reference/            run_trial.sh --setups-only: gait_cycle.txt and the trial's IK and CMC setups as
#                         run_trial.sh runs them (running them there gives the measured, as-is case alone)
#   ik_setup.xml, cmc_setup.xml  copies of those setups (the batch's base setup and its next one)
#   forces_setup.xml      TibiofemoralForcesTool: the tibiofemoral medial/lateral/total forces from the CMC states
#   alignment_batch.xml   the batch: 3 cases, 2, 4 (DM.osim as it is) and 6 deg valgus; per case IK, CMC, forces
# The batch's results: BATCH_FOLDER/results/summary.csv (README.md beside this script says what each column is).
#
# Options (passed to run_trial.sh): --initial-time T --final-time T, --duration D (a short test), --mode, --reserves.
# The model is DM.osim (../shared/data/tka-grand-challenge-DM beside the project): the batch's factors are its
# frames' (alignment_batch.xml derives them), so another model needs them derived anew.
# Environment: KNEESIM, the kneesim executable (as run_trial.sh). Exit status: 0 written; 1 bad input; 2 usage.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
usage() { echo "usage: $(sed -n '4p' "${BASH_SOURCE[0]}" | sed 's/^#   //')" >&2; exit 2; }
fail() { echo "write_batch.sh: $*" >&2; exit 1; }

pass=() positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --initial-time|--final-time|--duration|--mode|--reserves) [ $# -ge 2 ] || usage; pass+=("$1" "$2"); shift 2 ;;
    -h|--help) usage ;;
    --*) echo "write_batch.sh: unknown option $1" >&2; usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 3 ] || usage
trial_folder="${positional[0]}" trial="${positional[1]}" batch="${positional[2]}"
model="$root/../shared/data/tka-grand-challenge-DM/DM.osim"
[ -r "$model" ] || fail "$model: no such model file (the DM data set beside the project, ../shared/data/tka-grand-challenge-DM)"
model="$(cd "$(dirname "$model")" && pwd)/$(basename "$model")"
mkdir -p "$batch" || fail "$batch: cannot create the batch folder"
batch="$(cd "$batch" && pwd)"

# 1. The trial's gait cycle and its IK and CMC setups, exactly as run_trial.sh writes them (its checks included).
"$here/../dm_gait_cmc/run_trial.sh" --setups-only --model "$model" "${pass[@]}" "$trial_folder" "$trial" "$batch/reference" ||
  fail "run_trial.sh could not write the setups (above)"
ref="$batch/reference"
t0="$(sed -n 's/^initial_time=//p' "$ref/gait_cycle.txt")" toe_off="$(sed -n 's/^toe_off=//p' "$ref/gait_cycle.txt")"
tf="$(sed -n 's/^final_time=//p' "$ref/gait_cycle.txt")"
[ -n "$t0" ] && [ -n "$toe_off" ] || fail "$ref/gait_cycle.txt has no initial_time or toe_off (give a trial whose right foot strikes a force plate)"
# The setups live beside the batch, outside their results folder (reference/): what the CMC setup reads from
# there (the IK's motion) is then an output of each case, in its own results folder (BatchTool.h).
cp "$ref/${trial}_Setup_IK.xml" "$batch/ik_setup.xml" && cp "$ref/${trial}_Setup_CMC.xml" "$batch/cmc_setup.xml" || fail "cannot copy the setups into $batch"

# 2. The tibiofemoral forces from the CMC states (tools/TibiofemoralForceReplay.h).
cat > "$batch/forces_setup.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- The tibiofemoral forces of the CMC run (written by write_batch.sh): time,medial_N,lateral_N,total_N, compressive on
     the tibial insert along the tibia's long axis. -->
<OpenSimDocument Version="40000">
  <TibiofemoralForcesTool name="${trial}_forces">
    <model_file>$model</model_file>
    <states_file>$ref/${trial}_states.sto</states_file>
    <results_directory>$ref</results_directory>
    <output_file>tibiofemoral_forces.csv</output_file>
  </TibiofemoralForcesTool>
</OpenSimDocument>
XML

# 3. The batch: the template with the trial's stance (heel strike, toe-off) and window filled in.
sed -e "s|@TRIAL@|$trial|g; s|@T0@|$t0|g; s|@TOE_OFF@|$toe_off|g; s|@TF@|$tf|g" "$here/alignment_batch_template.xml" > "$batch/alignment_batch.xml" ||
  fail "$batch/alignment_batch.xml: cannot write it"
echo "written: $batch/alignment_batch.xml (stance $t0 to $toe_off s); run: ${KNEESIM:-$root/build/bin/kneesim} batch $batch/alignment_batch.xml -j 2"

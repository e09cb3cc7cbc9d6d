#!/usr/bin/env bash
# The thesis' cartilage thickness study (ch. 6; issue 19) on gait, as one batch: lenhart2015's natural knee walking
# (trial overground_17) with the knee CMC, for a total tibiofemoral thickness of 2, 4, 6, 8 and 10 mm.
#
#   examples/batch_thickness_gait/write_batch.sh [options] BATCH_FOLDER
#   build/bin/kneesim batch BATCH_FOLDER/thickness_gait_batch.xml -j 2      (or: kneesim run BATCH_FOLDER/...)
#
# writes into BATCH_FOLDER:
#   reference/            examples/lenhart2015_gait_cmc/run_gait.sh --setups-only (the grown femoral cartilage model in
#                         reference/model, the gait cycle, the IK and CMC setups), and the IK run once
#                         (reference/overground_17_ik.mot: the thickness changes no joint or marker)
#   cmc_setup.xml         the CMC setup as run_gait.sh writes it, its results in reference/cmc (outside the folder
#                         that holds the model and the IK motion, so that each case reads them as inputs, BatchTool.h)
#   thickness_gait_batch.xml  the batch (thickness_gait_batch_template.xml with the cycle filled in): 5 cases
# The batch's results: BATCH_FOLDER/results/summary.csv and report.html (README.md beside this script).
# Options (passed to run_gait.sh and run_trial.sh): --duration D (a short test), --initial-time T --final-time T.
# Environment: KNEESIM, KNEESIM_DATA (as run_gait.sh). Exit status: 0 written; 1 bad input or failed step; 2 usage.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
usage() { echo "usage: $(sed -n '5p' "${BASH_SOURCE[0]}" | sed 's/^#   //')" >&2; exit 2; }
fail() { echo "write_batch.sh: $*" >&2; exit 1; }
pass=() positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --initial-time|--final-time|--duration) [ $# -ge 2 ] || usage; pass+=("$1" "$2"); shift 2 ;;
    -h|--help) usage ;;
    --*) echo "write_batch.sh: unknown option $1" >&2; usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 1 ] || usage
kneesim="${KNEESIM:-$root/build/bin/kneesim}"
mkdir -p "${positional[0]}" || fail "${positional[0]}: cannot create the batch folder"
batch="$(cd "${positional[0]}" && pwd)"
ref="$batch/reference"

# 1. The model, the cycle and the setups, exactly as the gait pipeline writes them; then its IK, once.
"$here/../lenhart2015_gait_cmc/run_gait.sh" --setups-only "${pass[@]}" "$ref" || fail "run_gait.sh could not write the setups (above)"
"$kneesim" run "$ref/overground_17_Setup_IK.xml" || fail "the inverse kinematics failed (above; its setup is $ref/overground_17_Setup_IK.xml)"
t0="$(sed -n 's/^initial_time=//p' "$ref/gait_cycle.txt")" tf="$(sed -n 's/^final_time=//p' "$ref/gait_cycle.txt")" toe_off="$(sed -n 's/^toe_off=//p' "$ref/gait_cycle.txt")"
[ -n "$t0" ] && [ -n "$tf" ] && [ -n "$toe_off" ] || fail "$ref/gait_cycle.txt has no initial_time, final_time or toe_off (give a trial whose right foot strikes a force plate)"

# 2. The CMC setup, its own results in reference/cmc.
sed "s|<results_directory>[^<]*</results_directory>|<results_directory>$ref/cmc</results_directory>|" "$ref/overground_17_Setup_CMC.xml" > "$batch/cmc_setup.xml" ||
  fail "$batch/cmc_setup.xml: cannot write it"

# 3. The batch.
sed -e "s|@T0@|$t0|g; s|@TF@|$tf|g; s|@TOE_OFF@|$toe_off|g" "$here/thickness_gait_batch_template.xml" > "$batch/thickness_gait_batch.xml" || fail "$batch/thickness_gait_batch.xml: cannot write it"
echo "written: $batch/thickness_gait_batch.xml (cycle $t0 to $tf s); run: $kneesim batch $batch/thickness_gait_batch.xml -j 2"

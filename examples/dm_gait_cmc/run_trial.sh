#!/usr/bin/env bash
# The DM gait pipeline from a user's own trial files (issue 17): the right leg's gait cycle from the ground
# reactions, inverse kinematics with the knee's secondary coordinates held, computed muscle control with the knee
# free (contacts, ligaments, muscles, reserves, measured ground reactions), and the tibiofemoral contact forces.
#
#   examples/dm_gait_cmc/run_trial.sh [options] TRIAL_FOLDER TRIAL_NAME OUT_FOLDER
#
# reads TRIAL_FOLDER/TRIAL_NAME_new.trc, TRIAL_NAME_grf.sto and TRIAL_NAME_external_loads.xml (the Grand Challenge
# names) and writes into OUT_FOLDER:
#   gait_cycle.txt                       the cycle (kneesim gait-cycle), or the window given
#   TRIAL_NAME_Setup_IK.xml, _Setup_CMC.xml  the setups run (from DM_Setup_IK.xml, DM_Setup_CMC.xml beside this script)
#   TRIAL_NAME_ik.mot, _ik_marker_errors.sto  inverse kinematics
#   TRIAL_NAME_states.sto, _controls.sto, _pErr.sto, _log.txt, _report.html, ...  computed muscle control
#   tibiofemoral_forces.csv              time,medial_N,lateral_N,total_N: compressive forces on the tibial insert
#                                        along the tibia's long axis, the trial's own time (kneesim knee-report, which
#                                        also writes knee_report.html, where kneesim has it; else replayed from the
#                                        states by TibiofemoralForcesTool, tools/TibiofemoralForceReplay.h)
#   pipeline_log.txt                     every command run, with its output
# Exit status: 0 success; 1 bad input or a failed step (the message names it; every result up to the failure
# stays in OUT_FOLDER, and tibiofemoral_forces.csv is written from the CMC states reached); 2 usage.
#
# Options:
#   --initial-time T --final-time T  the window simulated instead of the gait cycle found from the ground reactions
#   --duration D        only the first D seconds of the window (a short test run, e.g. 0.05)
#   --model FILE        the model (default: DM.osim of ../shared/data/tka-grand-challenge-DM beside the project)
#   --reserves FILE     the reserve actuators (default: DM_reserve_actuators.xml beside the model)
#   --mode 6dof|tracked|auto  CMC with the 6-dof mode's prescribed/free/zero-acceleration coordinates (6dof), or,
#                       for a CMCTool without it, the prescribed coordinates tracked by reserves (tracked); auto
#                       (default): 6dof when kneesim's CMCTool has <prescribed_coordinates>
#   --ik-setup FILE     the IK template instead of DM_Setup_IK.xml (a copy with other weights or tasks; same @...@ fields)
#   --trc FILE --grf FILE --external-loads FILE  the trial's markers, ground reactions and external loads when they
#                       are not named as the Grand Challenge's (e.g. JAM's overground_17.trc, _grf.mot, _ext_loads.xml)
#   --heel-marker NAME --pelvis-markers A,B  the markers the gait cycle is found with (default R_Heel, R_Psis,L_Psis;
#                       kneesim gait-cycle: the next heel strike from the heel's path relative to the pelvis)
#   --contact NAME      the tibiofemoral contact force of the model (default knee_contact, DM.osim's; lenhart2015's
#                       is tf_contact) for tibiofemoral_forces.csv and the report
#   --title TEXT        the report's title (default "DM TRIAL_NAME")
#   --threads N         CMC evaluates a state's independent parts on N threads (kneesim --threads; default 1): the
#                       same results, in less wall time where N cores are free (bench/README.md, "Session 27, H1")
#   --skip-ik           reuse OUT_FOLDER/TRIAL_NAME_ik.mot from an earlier run
#   --setups-only       write gait_cycle.txt and the IK and CMC setups, run neither (a batch runs them per case:
#                       examples/batch_alignment_dm/write_batch.sh)
# Environment: KNEESIM, the kneesim executable (default: build/bin/kneesim of this project, else kneesim on PATH).
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

usage() {
  echo "usage: $(sed -n '6p' "${BASH_SOURCE[0]}" | sed 's/^#   //')" >&2
  echo "options: --initial-time T --final-time T --duration D --model FILE --reserves FILE --mode 6dof|tracked|auto --ik-setup FILE --trc FILE --grf FILE --external-loads FILE --heel-marker NAME --pelvis-markers A,B --contact NAME --title TEXT --threads N --skip-ik --setups-only (see the script's header)" >&2
  exit 2
}
fail() { echo "run_trial.sh: $*" >&2; exit 1; }

t0="" tf="" toe_off="" duration="" model="" reserves="" mode=auto skip_ik=0 setups_only=0 ik_template=""
trc="" grf="" loads="" heel_marker=R_Heel pelvis_markers=R_Psis,L_Psis contact=knee_contact title="" threads=1
positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --initial-time) [ $# -ge 2 ] || usage; t0="$2"; shift 2 ;;
    --final-time) [ $# -ge 2 ] || usage; tf="$2"; shift 2 ;;
    --duration) [ $# -ge 2 ] || usage; duration="$2"; shift 2 ;;
    --model) [ $# -ge 2 ] || usage; model="$2"; shift 2 ;;
    --reserves) [ $# -ge 2 ] || usage; reserves="$2"; shift 2 ;;
    --mode) [ $# -ge 2 ] || usage; mode="$2"; shift 2 ;;
    --ik-setup) [ $# -ge 2 ] || usage; ik_template="$2"; shift 2 ;;
    --trc) [ $# -ge 2 ] || usage; trc="$2"; shift 2 ;;
    --grf) [ $# -ge 2 ] || usage; grf="$2"; shift 2 ;;
    --external-loads) [ $# -ge 2 ] || usage; loads="$2"; shift 2 ;;
    --heel-marker) [ $# -ge 2 ] || usage; heel_marker="$2"; shift 2 ;;
    --pelvis-markers) [ $# -ge 2 ] || usage; pelvis_markers="$2"; shift 2 ;;
    --contact) [ $# -ge 2 ] || usage; contact="$2"; shift 2 ;;
    --title) [ $# -ge 2 ] || usage; title="$2"; shift 2 ;;
    --threads) [ $# -ge 2 ] || usage; threads="$2"; shift 2 ;;
    --skip-ik) skip_ik=1; shift ;;
    --setups-only) setups_only=1; shift ;;
    -h|--help) usage ;;
    --*) echo "run_trial.sh: unknown option $1" >&2; usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 3 ] || usage
trial_folder="${positional[0]}" trial="${positional[1]}" out="${positional[2]}"
case "$mode" in 6dof|tracked|auto) ;; *) echo "run_trial.sh: --mode must be 6dof, tracked or auto, got '$mode'" >&2; usage ;; esac
is_number() { [[ "$1" =~ ^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$ ]]; }
for v in "$t0" "$tf" "$duration"; do [ -z "$v" ] || is_number "$v" || fail "'$v' is not a number of seconds"; done
if { [ -n "$t0" ] && [ -z "$tf" ]; } || { [ -z "$t0" ] && [ -n "$tf" ]; }; then fail "give both --initial-time and --final-time, or neither (the gait cycle)"; fi
if [ -n "$t0" ] && ! awk -v a="$t0" -v b="$tf" 'BEGIN { exit !(b > a) }'; then fail "--final-time $tf is not after --initial-time $t0"; fi
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || fail "--threads must be a whole number >= 1, got '$threads'"
if [ -n "$duration" ] && ! awk -v d="$duration" 'BEGIN { exit !(d > 0) }'; then fail "--duration must be > 0 s, got $duration"; fi

# The executable, the inputs.
kneesim="${KNEESIM:-}"
if [ -z "$kneesim" ]; then
  if [ -x "$root/build/bin/kneesim" ]; then kneesim="$root/build/bin/kneesim"; else kneesim="$(command -v kneesim || true)"; fi
fi
[ -n "$kneesim" ] && [ -x "$kneesim" ] || fail "no kneesim executable (build it: cmake --build build --target kneesim, or set KNEESIM=PATH)"
[ -d "$trial_folder" ] || fail "$trial_folder: no such trial folder (give the folder holding ${trial}_new.trc, ${trial}_grf.sto and ${trial}_external_loads.xml)"
trial_folder="$(cd "$trial_folder" && pwd)"
# A file given by an option is read as given (relative to the working directory); absolute() makes its path absolute.
absolute() { printf '%s/%s' "$(cd "$(dirname "$1")" && pwd)" "$(basename "$1")"; }
for f in trc grf loads; do
  [ -z "${!f}" ] || [ -r "${!f}" ] || fail "${!f}: no such file (given as --$( [ $f = loads ] && echo external-loads || echo $f))"
  [ -z "${!f}" ] || printf -v "$f" '%s' "$(absolute "${!f}")"
done
[ -n "$trc" ] || trc="$trial_folder/${trial}_new.trc"
[ -n "$grf" ] || grf="$trial_folder/${trial}_grf.sto"
[ -n "$loads" ] || loads="$trial_folder/${trial}_external_loads.xml"
for f in "$trc" "$grf" "$loads"; do
  [ -r "$f" ] || fail "$f: no such file (the trial's files are named TRIAL_NAME_new.trc, TRIAL_NAME_grf.sto and TRIAL_NAME_external_loads.xml; check TRIAL_FOLDER and TRIAL_NAME, or give --trc, --grf, --external-loads)"
done
[ -n "$title" ] || title="DM $trial"
[ -n "$model" ] || model="$root/../shared/data/tka-grand-challenge-DM/DM.osim"
[ -r "$model" ] || fail "$model: no such model file (give --model DM.osim)"
model="$(absolute "$model")"
[ -n "$ik_template" ] || ik_template="$here/DM_Setup_IK.xml"
[ -r "$ik_template" ] || fail "$ik_template: no such IK setup template (give --ik-setup a copy of $here/DM_Setup_IK.xml)"
[ -n "$reserves" ] || reserves="$(dirname "$model")/DM_reserve_actuators.xml"
[ -r "$reserves" ] || fail "$reserves: no such reserve actuator file (give --reserves DM_reserve_actuators.xml)"
reserves="$(absolute "$reserves")"
mkdir -p "$out" || fail "$out: cannot create the output folder"
out="$(cd "$out" && pwd)"
log="$out/pipeline_log.txt"
: > "$log" || fail "$log: cannot write in the output folder"
say() { echo "$*"; echo "$*" >> "$log"; }
# Runs kneesim with its output shown and logged; returns its exit status.
step() {
  echo "\$ $kneesim $*" >> "$log"
  "$kneesim" "$@" 2>&1 | tee -a "$log"
  return "${PIPESTATUS[0]}"
}

# The ground reactions the external loads read (their <datafile>, relative to the XML), and the time ranges.
datafile="$(sed -n 's:.*<datafile>[[:space:]]*\([^<]*[^<[:space:]]\)[[:space:]]*</datafile>.*:\1:p' "$loads" | head -1)"
[ -n "$datafile" ] || fail "$loads: no <datafile> (the ground reactions file, e.g. ${trial}_grf.sto); add it to the ExternalLoads"
case "$datafile" in /*) grf_used="$datafile" ;; *) grf_used="$trial_folder/$datafile" ;; esac
[ -r "$grf_used" ] || fail "$loads: its <datafile> $datafile is not there ($grf_used); name the trial's ground reactions (${trial}_grf.sto)"
[ "$(cd "$(dirname "$grf_used")" && pwd)/$(basename "$grf_used")" = "$grf" ] || say "note: $loads reads $grf_used, not $(basename "$grf"); that file is the one applied and checked"
# First and last time of a .sto (after endheader and the labels) or of a .trc (from line 6).
sto_range() { awk 'f == 2 && NF { if (first == "") first = $1; last = $1 } f == 1 { f = 2 } /^endheader/ { f = 1 } END { print first, last }' "$1"; }
trc_range() { awk -F'\t' 'NR > 5 && NF > 2 && $2 != "" { if (first == "") first = $2; last = $2 } END { print first, last }' "$1"; }
read -r grf_first grf_last < <(sto_range "$grf_used")
read -r trc_first trc_last < <(trc_range "$trc")
[ -n "$grf_first" ] || fail "$grf_used: no data rows after endheader"
[ -n "$trc_first" ] || fail "$trc: no frames"

# Every marker the IK setup needs must be in the .trc (line 4 names them); the "optional" ones (static-trial
# landmarks) are dropped when absent.
trc_markers=" $(sed -n '4p' "$trc" | tr -d '\r' | cut -f3- | tr '\t' '\n' | sed '/^$/d' | tr '\n' ' ') "
missing="" dropped=""
while read -r name optional; do
  case "$trc_markers" in *" $name "*) continue ;; esac
  if [ "$optional" = optional ]; then dropped="$dropped $name"; else missing="$missing $name"; fi
done < <(sed -n 's:.*<IKMarkerTask name="\([^"]*\)"><apply>true</apply>.*<!-- \(optional\) -->.*:\1 \2:p; s:.*<IKMarkerTask name="\([^"]*\)"><apply>true</apply>[^!]*$:\1:p' "$ik_template")
if [ -n "$missing" ]; then
  fail "$trc lacks $(echo $missing | wc -w) of the model's markers that the inverse kinematics tracks:$missing
(line 4 of the .trc names its markers; $(basename "$model") names them as the Grand Challenge files do, e.g. R_Asis). Rename the .trc's columns to the model's names, or set <apply>false</apply> for them in a copy of $ik_template and pass it as --ik-setup COPY"
fi
[ -z "$dropped" ] || say "note: $trc has no column for the static-trial marker(s)$dropped: their IK tasks are dropped"

# 1. The window: the right leg's gait cycle from the ground reactions (and the markers), or the one given.
if [ -z "$t0" ]; then
  say "== gait cycle of the right foot: kneesim gait-cycle"
  step gait-cycle "$loads" "$trc" calcn_r "$heel_marker" "$pelvis_markers" > "$out/gait_cycle.txt" || fail "the gait cycle could not be found (above); give --initial-time and --final-time"
  t0="$(sed -n 's/^initial_time=//p' "$out/gait_cycle.txt")" tf="$(sed -n 's/^final_time=//p' "$out/gait_cycle.txt")"
  is_number "$t0" && is_number "$tf" || fail "kneesim gait-cycle printed no initial_time/final_time ($out/gait_cycle.txt)"
  toe_off="$(sed -n 's/^toe_off=//p' "$out/gait_cycle.txt")"
else
  printf '# the window given on the command line\ninitial_time=%s\nfinal_time=%s\n' "$t0" "$tf" > "$out/gait_cycle.txt"
fi
cycle_t0="$t0" cycle_tf="$tf"  # the whole cycle (the report's 0-100 %), before --duration shortens the window
if [ -n "$duration" ]; then
  tf="$(awk -v a="$t0" -v d="$duration" -v b="$tf" 'BEGIN { e = a + d; if (e > b) e = b; printf "%.10g", e }')"
  echo "# --duration $duration: simulated up to final_time=$tf" >> "$out/gait_cycle.txt"
fi
say "window: $t0 to $tf s"
# Both files must cover the window (half a frame of slack at each end: the times are rounded to the file's precision).
covers() { awk -v a="$1" -v b="$2" -v t0="$3" -v tf="$4" -v e="$5" 'BEGIN { exit !(a <= t0 + e && b >= tf - e) }'; }
covers "$grf_first" "$grf_last" "$t0" "$tf" 0.0005 ||
  fail "$grf_used: the ground reactions cover $grf_first to $grf_last s, not the window $t0 to $tf s (the right leg's gait cycle or the times given); give ground reactions over the whole cycle, or --initial-time/--final-time within $grf_first to $grf_last s"
covers "$trc_first" "$trc_last" "$t0" "$tf" 0.0042 ||
  fail "$trc: the markers cover $trc_first to $trc_last s, not the window $t0 to $tf s; give --initial-time/--final-time within them"

# 2. Inverse kinematics with the knee's secondary coordinates held (DM_Setup_IK.xml says why).
ik_setup="$out/${trial}_Setup_IK.xml" ik_mot="$out/${trial}_ik.mot"
# 0.25 s of margin, within the markers' frames: CMC's start-up window begins 0.03 s before the cycle, and the
# desired kinematics' 6 Hz low-pass (OpenSim's 3rd-order Butterworth run both ways, functions/ButterworthLowpass.h)
# still feels a data end ~0.15 s in (time constant 1/(2 pi 6 Hz) = 27 ms, 1 % after ~5 of them). With 0.05 s the
# heel-strike state moved with the IK's length (session 24, H2: og1's contact at t0 447 N or 909 N).
ik_t0="$(awk -v t="$t0" -v f="$trc_first" 'BEGIN { v = t - 0.25; if (v < f) v = f; printf "%.10g", v }')"
ik_tf="$(awk -v t="$tf" -v l="$trc_last" 'BEGIN { v = t + 0.25; if (v > l) v = l; printf "%.10g", v }')"
esc() { printf '%s' "$1" | sed 's/[&|\\]/\\&/g'; }
sed_drop=""
for name in $dropped; do sed_drop="$sed_drop/<IKMarkerTask name=\"$name\">/d;"; done
sed -e "$sed_drop" -e "s|@NAME@|$(esc "$trial")|g; s|@MODEL@|$(esc "$model")|g; s|@TRC@|$(esc "$trc")|g; s|@OUT@|$(esc "$out")|g" \
    -e "s|@IK_T0@|$ik_t0|g; s|@IK_TF@|$ik_tf|g" "$ik_template" > "$ik_setup" || fail "$ik_setup: cannot write it"
if [ "$setups_only" = 1 ]; then
  say "== inverse kinematics: $ik_setup written (--setups-only)"
elif [ "$skip_ik" = 1 ] && [ -s "$ik_mot" ]; then
  say "== inverse kinematics: reusing $ik_mot (--skip-ik)"
else
  say "== inverse kinematics: $ik_setup"
  step run "$ik_setup" || fail "inverse kinematics failed (above; its setup is $ik_setup, the frames solved before the failure are in $ik_mot)"
fi

# 3. Computed muscle control with the knee free.
if [ "$mode" = auto ]; then
  if "$kneesim" list-types CMCTool 2>/dev/null | grep -q prescribed_coordinates; then mode=6dof; else mode=tracked; fi
  say "CMC mode: $mode (auto: kneesim's CMCTool $( [ $mode = 6dof ] && echo has || echo lacks) <prescribed_coordinates>)"
fi
cmc_setup="$out/${trial}_Setup_CMC.xml"
if [ "$mode" = 6dof ]; then
  tasks="$here/DM_CMC_Tasks.xml" force_sets="$reserves" drop6=""
else
  tasks="$here/DM_CMC_Tasks_without_6dof_mode.xml" force_sets="$reserves $here/DM_left_patella_reserves.xml" drop6='/<!-- 6dof -->/d'
fi
sed -e "${drop6}" -e "s|@NAME@|$(esc "$trial")|g; s|@MODEL@|$(esc "$model")|g; s|@OUT@|$(esc "$out")|g; s|@FORCE_SET_FILES@|$(esc "$force_sets")|g" \
    -e "s|@T0@|$t0|g; s|@TF@|$tf|g; s|@EXTERNAL_LOADS@|$(esc "$loads")|g; s|@IK_MOT@|$(esc "$ik_mot")|g; s|@TASKS@|$(esc "$tasks")|g" \
    "$here/DM_Setup_CMC.xml" > "$cmc_setup" || fail "$cmc_setup: cannot write it"
if [ "$setups_only" = 1 ]; then say "== computed muscle control ($mode): $cmc_setup written (--setups-only)"; exit 0; fi
say "== computed muscle control ($mode): $cmc_setup"
start=$(date +%s)
if [ "$threads" = 1 ]; then step run "$cmc_setup"; else step run --threads "$threads" "$cmc_setup"; fi
cmc_status=$?
say "CMC: exit status $cmc_status after $(( $(date +%s) - start )) s"

# 4. The outputs and the report: `kneesim knee-report` (tools/KneeGaitReport.h: tibiofemoral_forces.csv from the run's
# NAME_forces.sto, knee_report.html against the implant's forces where the trial has them) where this kneesim has it;
# the forces alone replayed from the states otherwise, or when it wrote none. Either way from what CMC reached: all
# of the window, or the part up to a failure.
states="$out/${trial}_states.sto" csv="$out/tibiofemoral_forces.csv"
rm -f "$csv"
if "$kneesim" --help 2>/dev/null | grep -q "knee-report"; then
  report=(knee-report "$out" --cycle "$cycle_t0" "$cycle_tf" --model "$model" --contact "$contact" --out "$out" --title "$title")
  is_number "$toe_off" && report+=(--toe-off "$toe_off")
  measured="$trial_folder/../knee_forces/${trial}_tibial_forces.csv"
  [ -r "$measured" ] && report+=(--measured "$measured")
  fluoroscopy="$trial_folder/../fluoroscopy/Fluoroscopic Gait Data.sto"
  [ -r "$fluoroscopy" ] && report+=(--fluoroscopy "$fluoroscopy")
  say "== outputs and report: kneesim knee-report"
  step "${report[@]}" || say "note: kneesim knee-report failed (above)"
fi
if [ ! -s "$csv" ] && [ -s "$states" ]; then
  say "== tibiofemoral forces from the states: $csv"
  step tool TibiofemoralForcesTool "model_file=$model" "contact_force=$contact" "states_file=$states" "results_directory=$out" "output_file=tibiofemoral_forces.csv" ||
    say "note: the tibiofemoral forces could not be replayed (above)"
fi
forces_status=1
[ -s "$csv" ] && forces_status=0

if [ "$cmc_status" != 0 ]; then
  fail "computed muscle control failed (above; log ${trial}_log.txt). The results up to the failure are in $out$( [ "$forces_status" = 0 ] && echo ", tibiofemoral_forces.csv included")"
fi
[ "$forces_status" = 0 ] || fail "the tibiofemoral forces could not be written (above); the CMC results are in $out"
say "done: $out/tibiofemoral_forces.csv"

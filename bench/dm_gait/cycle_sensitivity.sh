#!/usr/bin/env bash
# Sensitivity of the DM gait cycle's results to CMC's window and the integrator's tolerance (issue 17, Measure):
# which digits of the tibiofemoral contact force a user can trust.
#
#   bench/dm_gait/cycle_sensitivity.sh [options] OUT_FOLDER
#
# Runs from the repository root. For each setting (cmc_time_window T [s], integrator_error_tolerance e) it runs the
# whole gait cycle with examples/dm_gait_cmc/run_trial.sh: the inverse kinematics once (the first setting, or
# --ik FILE), then for every setting a copy of examples/dm_gait_cmc in OUT_FOLDER/setups/NAME whose DM_Setup_CMC.xml
# carries the setting's two values (nothing else changed), run with --skip-ik on the same IK, so CMC and
# `kneesim knee-report` run exactly as run_trial.sh runs them. Every kneesim call is timed with /usr/bin/time
# (user + sys CPU, wall) into OUT_FOLDER/NAME/times.txt. Then bench/dm_gait/cycle_table.py prints, per setting:
# the windows and failed windows, CPU [s] of the CMC step and of the whole pipeline, the wall-time split of CMC's
# log, the tracking RMS of the four tracked coordinates (NAME_pErr.sto, deg), the contact against the measured
# (knee-report's total, medial and lateral RMS [BW], the recomputed split) and the RMS and largest difference of the
# total (and medial, lateral) contact force against the reference setting over the cycle [N and BW] (on the coarser
# of the two settings' report times, the finer one interpolated linearly there: the window times of T = 0.005 and
# 0.02 s contain, or are contained in, those of 0.01 s, so no interpolation error enters).
# The table is also written to OUT_FOLDER/table.md. One cycle at a time, each at `nice` (NICE, default 10).
#
# Options:
#   --settings "T:e T:e ..."   the settings, the reference first (default: "0.01:1e-5 0.005:1e-5 0.02:1e-5
#                              0.01:1e-4 0.01:1e-6": the setup's own 0.01 s / 1e-5, then each value alone changed)
#   --trial-folder DIR --trial NAME  the trial (default: og1 of ../shared/data/tka-grand-challenge-DM)
#   --ik FILE                  a finished IK .mot of the same trial and run_trial.sh version (its window plus 0.25 s
#                              either side) instead of running IK
#   --duration D               only the first D s of the cycle (a quick check of the script, e.g. 0.02)
#   --table-only               only print the table from OUT_FOLDER's runs
# Environment: KNEESIM (default build/bin/kneesim), NICE (default 10).
# Cost: ~2 min CPU per cycle at the reference (session 24, og1), about twice that at T = 0.005 s.
# Exit status: 0 done (a failed CMC is a row of the table, not an error); 1 bad input; 2 usage.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
usage() {
  echo "usage: bench/dm_gait/cycle_sensitivity.sh [--settings \"T:e ...\"] [--trial-folder DIR --trial NAME] [--ik FILE] [--duration D] [--table-only] OUT_FOLDER" >&2
  exit 2
}
fail() { echo "cycle_sensitivity.sh: $*" >&2; exit 1; }

settings="0.01:1e-5 0.005:1e-5 0.02:1e-5 0.01:1e-4 0.01:1e-6"
trial_folder="$root/../shared/data/tka-grand-challenge-DM/experimental_data/motion_analysis" trial=DM_ngait_og1
ik="" duration="" table_only=0 out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --settings) [ $# -ge 2 ] || usage; settings="$2"; shift 2 ;;
    --trial-folder) [ $# -ge 2 ] || usage; trial_folder="$2"; shift 2 ;;
    --trial) [ $# -ge 2 ] || usage; trial="$2"; shift 2 ;;
    --ik) [ $# -ge 2 ] || usage; ik="$2"; shift 2 ;;
    --duration) [ $# -ge 2 ] || usage; duration="$2"; shift 2 ;;
    --table-only) table_only=1; shift ;;
    -h|--help) usage ;;
    --*) echo "cycle_sensitivity.sh: unknown option $1" >&2; usage ;;
    *) [ -z "$out" ] || usage; out="$1"; shift ;;
  esac
done
[ -n "$out" ] || usage
mkdir -p "$out" || fail "$out: cannot create the output folder"
out="$(cd "$out" && pwd)"
names=()
for s in $settings; do
  T="${s%%:*}" e="${s#*:}"
  [[ "$s" == *:* && "$T" =~ ^[0-9.eE+-]+$ && "$e" =~ ^[0-9.eE+-]+$ ]] || fail "--settings: '$s' is not T:e (e.g. 0.01:1e-5)"
  names+=("T${T}_tol${e}")
done
table() { python3 "$here/cycle_table.py" "$out" "$trial" "${names[@]}" | tee "$out/table.md"; }
if [ "$table_only" = 1 ]; then table; exit 0; fi

kneesim="${KNEESIM:-$root/build/bin/kneesim}"
[ -x "$kneesim" ] || fail "$kneesim: no kneesim executable (cmake --build build --target kneesim, or set KNEESIM)"
kneesim="$(cd "$(dirname "$kneesim")" && pwd)/$(basename "$kneesim")"
[ -x /usr/bin/time ] || fail "/usr/bin/time is needed for the CPU times (apt-get install time)"
[ -d "$trial_folder" ] || fail "$trial_folder: no such trial folder"
model="$root/../shared/data/tka-grand-challenge-DM/DM.osim"
[ -r "$model" ] || fail "$model: no DM model (../shared/data beside the project)"
[ -z "$ik" ] || [ -r "$ik" ] || fail "$ik: no such IK file (--ik)"
template="$root/examples/dm_gait_cmc"

# kneesim, timed: one line per call in $KNEESIM_TIMES: user sys wall [s], the subcommand and its last argument's name.
wrapper="$out/timed_kneesim.sh"
cat > "$wrapper" <<'EOF'
#!/usr/bin/env bash
last="${!#}"; tag="$(printf '%s %s' "${1:-}" "$(basename -- "$last")" | tr -d '%')"
exec /usr/bin/time -a -o "$KNEESIM_TIMES" -f "%U %S %e $tag" "$KNEESIM_REAL" "$@"
EOF
chmod +x "$wrapper"

ik_done="$ik"
for i in "${!names[@]}"; do
  name="${names[$i]}" s="$(echo $settings | cut -d' ' -f$((i + 1)))"
  T="${s%%:*}" e="${s#*:}"
  setup_dir="$out/setups/$name" run_dir="$out/$name"
  rm -rf "$setup_dir" "$run_dir"
  mkdir -p "$setup_dir" "$run_dir"
  cp "$template"/* "$setup_dir/"
  sed -i -e "s|<cmc_time_window>[^<]*</cmc_time_window>|<cmc_time_window>$T</cmc_time_window>|" \
         -e "s|<integrator_error_tolerance>[^<]*</integrator_error_tolerance>|<integrator_error_tolerance>$e</integrator_error_tolerance>|" \
         "$setup_dir/DM_Setup_CMC.xml"
  grep -q "<cmc_time_window>$T</cmc_time_window>" "$setup_dir/DM_Setup_CMC.xml" &&
    grep -q "<integrator_error_tolerance>$e</integrator_error_tolerance>" "$setup_dir/DM_Setup_CMC.xml" ||
    fail "$template/DM_Setup_CMC.xml: no <cmc_time_window> or <integrator_error_tolerance> to set"
  args=(--model "$model")
  [ -z "$duration" ] || args+=(--duration "$duration")
  if [ -n "$ik_done" ]; then cp "$ik_done" "$run_dir/${trial}_ik.mot"; args+=(--skip-ik); fi
  echo "== $name: cmc_time_window $T s, integrator_error_tolerance $e ($(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
  KNEESIM="$wrapper" KNEESIM_REAL="$kneesim" KNEESIM_TIMES="$run_dir/times.txt" \
    nice -n "${NICE:-10}" "$setup_dir/run_trial.sh" "${args[@]}" "$trial_folder" "$trial" "$run_dir" > "$run_dir/run_trial_output.txt" 2>&1
  echo "   run_trial.sh exit status $? ($(date -u +%H:%M:%S) UTC); $(tail -2 "$run_dir/${trial}_log.txt" 2>/dev/null | head -1)"
  [ -n "$ik_done" ] || { [ -s "$run_dir/${trial}_ik.mot" ] && ik_done="$run_dir/${trial}_ik.mot"; }
done
table

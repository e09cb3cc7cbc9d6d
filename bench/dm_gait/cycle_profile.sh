#!/usr/bin/env bash
# Where the DM gait cycle's CMC spends its time (issue 17, Measure): a perf profile of one whole cycle split into
# contact, ligaments, muscles, Simbody, IPOPT and CVODE and into CMC's phases, and CVODE against RungeKuttaMerson.
#
#   bench/dm_gait/cycle_profile.sh [--perf] [--integrators D [--only NAME]] OUT_FOLDER RUN_FOLDER
#
# Runs from the repository root. RUN_FOLDER is a finished run_trial.sh (or cycle_sensitivity.sh) run of the cycle:
# its filled TRIAL_Setup_CMC.xml and IK .mot are reused (nothing else of it is read or written).
#   --perf           the whole cycle again under `perf record -F 100 --call-graph dwarf,16384` into OUT_FOLDER/perf,
#                    then bench/dm_gait/perf_split.py's tables (OUT_FOLDER/perf/split.md); the CPU of the run
#                    with perf (it costs a few per cent) in OUT_FOLDER/perf/time.txt
#   --integrators D  the first D s of the cycle (e.g. 0.02: two windows) with CVODE and with RungeKuttaMerson, the
#                    same setup otherwise (OUT_FOLDER/CVODE_D, OUT_FOLDER/RungeKuttaMerson_D): CPU (time.txt), the
#                    CMC log's wall split and the integrator's counts (its last line); a window's integration cost
#                    over the cycle is then integration / windows x the cycle's windows (D = the cycle's duration,
#                    1.175 s on og1: the whole cycle)
#   --only NAME      only this integrator (CVODE or RungeKuttaMerson) with --integrators
# Every run at `nice` (NICE, default 10), one after the other. Environment: KNEESIM (default build/bin/kneesim).
# Exit status: 0 done; 1 bad input; 2 usage.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
usage() { echo "usage: bench/dm_gait/cycle_profile.sh [--perf] [--integrators D [--only NAME]] OUT_FOLDER RUN_FOLDER" >&2; exit 2; }
fail() { echo "cycle_profile.sh: $*" >&2; exit 1; }
perf=0 duration="" integrators="CVODE RungeKuttaMerson" positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --perf) perf=1; shift ;;
    --integrators) [ $# -ge 2 ] || usage; duration="$2"; shift 2 ;;
    --only) [ $# -ge 2 ] || usage; integrators="$2"; shift 2 ;;
    -h|--help) usage ;;
    --*) echo "cycle_profile.sh: unknown option $1" >&2; usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 2 ] || usage
[ "$perf" = 1 ] || [ -n "$duration" ] || fail "nothing to do: give --perf and/or --integrators D"
out="${positional[0]}" run="${positional[1]}"
setup="$(ls "$run"/*_Setup_CMC.xml 2>/dev/null | head -1)"
[ -n "$setup" ] || fail "$run: no *_Setup_CMC.xml (give the folder of a finished run_trial.sh run)"
kneesim="${KNEESIM:-$root/build/bin/kneesim}"
[ -x "$kneesim" ] || fail "$kneesim: no kneesim executable (cmake --build build --target kneesim, or set KNEESIM)"
[ -x /usr/bin/time ] || fail "/usr/bin/time is needed for the CPU times"
mkdir -p "$out" || fail "$out: cannot create it"
out="$(cd "$out" && pwd)"

# A copy of the setup writing into $1, with the sed expressions $2...
copy_setup() {
  local dir="$1"; shift
  mkdir -p "$dir"
  sed -e "s|<results_directory>[^<]*</results_directory>|<results_directory>$dir</results_directory>|" "$@" "$setup" > "$dir/setup.xml"
}
cpu() { /usr/bin/time -f "%U %S %e user sys wall [s]" -o "$1/time.txt" nice -n "${NICE:-10}" "${@:2}"; }

if [ "$perf" = 1 ]; then
  command -v perf > /dev/null || fail "perf is not installed"
  copy_setup "$out/perf"
  echo "== perf, the whole cycle ($(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
  cpu "$out/perf" perf record -q -F 100 --call-graph dwarf,16384 -o "$out/perf/perf.data" "$kneesim" run "$out/perf/setup.xml" > "$out/perf/run.txt" 2>&1 ||
    echo "   the run failed (its output: $out/perf/run.txt)"
  nice perf script --no-inline -F ip,sym,dso -i "$out/perf/perf.data" > "$out/perf/stacks.txt" 2> /dev/null
  python3 "$here/perf_split.py" "$out/perf/stacks.txt" | tee "$out/perf/split.md"
  echo "CPU: $(cat "$out/perf/time.txt")"; tail -3 "$out"/perf/*_log.txt
fi
if [ -n "$duration" ]; then
  t0="$(sed -n 's:.*<initial_time>\([^<]*\)</initial_time>.*:\1:p' "$setup")"
  tf="$(awk -v a="$t0" -v d="$duration" 'BEGIN { printf "%.10g", a + d }')"
  for integrator in $integrators; do
    dir="$out/${integrator}_$duration"
    copy_setup "$dir" -e "s|<integrator>[^<]*</integrator>|<integrator>$integrator</integrator>|" -e "s|<final_time>[^<]*</final_time>|<final_time>$tf</final_time>|"
    echo "== $integrator, $t0 to $tf s ($(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
    cpu "$dir" "$kneesim" run "$dir/setup.xml" > "$dir/run.txt" 2>&1 || echo "   the run failed (its output: $dir/run.txt)"
    echo "CPU: $(cat "$dir/time.txt")"; tail -3 "$dir"/*_log.txt
  done
fi

#!/usr/bin/env bash
# One DM gait cycle (issue 17, "Measure": the knee co-simulation with --broadphase gpu) on the device machine, with
# the CPU broadphase run on the same machine for the ratio and the agreement:
#
#   bench/gpu/run_dm_gait_on_device.sh [OUTDIR]     (repository root; OUTDIR defaults to $OUT)
#
# Needs .devpkg/kneesim-pkg.tar.xz (bench/gpu/package_for_device.sh) and the DM data under
# .deps/data/tka-grand-challenge-DM (DM.osim, DM_reserve_actuators.xml, Geometry/, experimental_data/; bench/README.md,
# "DM gait cycle on the GPU"). Runs examples/dm_gait_cmc/run_trial.sh --setups-only on og1 (the gait cycle, the IK and
# CMC setups), the IK once, then the CMC of the whole cycle twice, --broadphase cpu and --broadphase gpu, one after the
# other, and kneesim knee-report on each (RMS against the implant's forces). Writes into OUTDIR: setup/ (the cycle and
# setups), cpu/ and gpu/ (each run's log, forces, pErr, knee_report.html, tibiofemoral_forces.csv, time.txt) and
# summary.txt (wall times, CVODE steps, the largest difference of the total tibiofemoral force between the two).
# KNEESIM_DURATION=D simulates only the first D s of the cycle (a check of the script).
set -u -o pipefail
out=${1:-${OUT:?give OUTDIR or set OUT}}
mkdir -p "$out"
root=$PWD
source bench/gpu/device_package.sh
export KNEESIM=$pkg/bin/kneesim
dm=$root/.deps/data/tka-grand-challenge-DM
trial=DM_ngait_og1
work=/tmp/kneesim-dm-gait
rm -rf "$work" && mkdir -p "$work"
summary=$out/summary.txt
{ echo "machine: $(nvidia-smi --query-gpu=name --format=csv,noheader | head -1), $(nproc) cores"; date -u; } | tee "$summary"

examples/dm_gait_cmc/run_trial.sh --setups-only ${KNEESIM_DURATION:+--duration "$KNEESIM_DURATION"} --model "$dm/DM.osim" "$dm/experimental_data/motion_analysis" "$trial" "$work/setup" > "$out/setup.log" 2>&1 ||
  { echo "run_trial.sh --setups-only failed" | tee -a "$summary"; cat "$out/setup.log"; exit 1; }
"$KNEESIM" run "$work/setup/${trial}_Setup_IK.xml" >> "$out/setup.log" 2>&1 || { echo "IK failed" | tee -a "$summary"; tail "$out/setup.log"; exit 1; }
read -r t0 tf < <(sed -n 's/^initial_time=//p; s/^final_time=//p' "$work/setup/gait_cycle.txt" | tr '\n' ' ')
toe_off=$(sed -n 's/^toe_off=//p' "$work/setup/gait_cycle.txt")

for bp in cpu gpu; do
  dir=$work/$bp && mkdir -p "$dir"
  sed "s|<results_directory>[^<]*</results_directory>|<results_directory>$dir</results_directory>|" "$work/setup/${trial}_Setup_CMC.xml" > "$dir/setup.xml"
  start=$(date +%s.%N)
  timeout "${KNEESIM_RUN_TIMEOUT:-280}" "$KNEESIM" run "$dir/setup.xml" --broadphase "$bp" > "$dir/run.log" 2>&1
  status=$?
  end=$(date +%s.%N)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  "$KNEESIM" knee-report "$dir" --cycle "$t0" "$tf" --toe-off "$toe_off" --model "$dm/DM.osim" --contact knee_contact \
    --measured "$dm/experimental_data/knee_forces/${trial}_tibial_forces.csv" --out "$dir" --title "DM $trial ($bp broadphase)" >> "$dir/run.log" 2>&1
  echo "$bp: exit $status, wall $wall s; $(grep -h '^wall time:\|^integrator:\|^windows:' "$dir/${trial}_log.txt" 2>/dev/null | tr '\n' ' ')" | tee -a "$summary"
  grep -h "broadphase\|GPU\|gpu" "$dir/run.log" | head -3 | sed "s/^/  $bp: /" | tee -a "$summary"
  grep -h "RMS\|R^2\|peak" "$dir/run.log" | head -6 | sed "s/^/  $bp: /" | tee -a "$summary"
  mkdir -p "$out/$bp" && cp "$dir"/*.txt "$dir"/*.log "$dir"/*.html "$dir"/*.csv "$dir"/*_forces.sto "$dir"/*_pErr.sto "$out/$bp/" 2>/dev/null
done
cp "$work/setup/gait_cycle.txt" "$work/setup/${trial}_Setup_CMC.xml" "$out/" 2>/dev/null
# Agreement: the total tibiofemoral force of the two runs, row by row (the same window times).
python3 - "$work/cpu/tibiofemoral_forces.csv" "$work/gpu/tibiofemoral_forces.csv" <<'PY' | tee -a "$summary"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
n = min(len(a), len(b))
d = [abs(float(a[i]["total_N"]) - float(b[i]["total_N"])) for i in range(n)]
peak = max(float(r["total_N"]) for r in a[:n])
print(f"rows cpu {len(a)}, gpu {len(b)}; largest |total_cpu - total_gpu| {max(d):.3f} N (peak total {peak:.1f} N), mean {sum(d)/n:.3f} N")
PY

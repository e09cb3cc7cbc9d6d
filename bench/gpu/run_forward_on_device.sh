#!/usr/bin/env bash
# End to end on the device machine (issue 4, item 6): contact-heavy forward simulations run by `kneesim`
# with the CPU and with the GPU broadphase, the contact-force histories compared and the wall times taken.
#
#   bench/gpu/run_forward_on_device.sh [OUTDIR]     (repository root; OUTDIR defaults to $OUT)
#
# Needs .devpkg/kneesim-pkg.tar.xz (bench/gpu/package_for_device.sh, here) and DM.osim with its two contact
# meshes under .deps/data/tka-grand-challenge-DM (bench/README.md, "GPU broadphase (H100)"). Cases:
#   dm      DM's implant pair (15,042 + 24,960 triangles), 88 ligaments, 1500 N compression, 0.3 s;
#   knee-E  the generated knee at element size E mm (both contact pairs), 1500 N, flexion locked at 0.
# Also runs the packaged GPU tests and gpu_contact_bench (KNEESIM_BENCH=0 skips the benchmark).
# Writes forward.log, compare_*.txt, bench.log and gpu_bench.json into OUTDIR.
set -u -o pipefail
out=${1:-${OUT:?give OUTDIR or set OUT}}
mkdir -p "$out"
root=$PWD
source bench/gpu/device_package.sh
# The tests load the plugins from their build folder.
built_plugins=$(cat "$pkg/build_plugin_dir" 2>/dev/null)
if [ -n "$built_plugins" ] && [ ! -e "$built_plugins" ]; then
  mkdir -p "$(dirname "$built_plugins")" && ln -s "$pkg/plugins" "$built_plugins"
fi
export KNEESIM_SHARED_DATA=$root/.deps/data
kneesim=$pkg/bin/kneesim
work=/tmp/kneesim-forward
rm -rf "$work" && mkdir -p "$work"
nproc_all=$(nproc)
log=$out/forward.log
: >"$log"

echo "== GPU tests (built with the package)" | tee -a "$log"
"$pkg/bin/geometry_gpu_tests" 2>&1 | grep -E "^\[gpu\]|test cases|assertions|FAILED" | tee -a "$log"
"$pkg/bin/contact_tests" "*roadphase*" 2>&1 | tail -3 | tee -a "$log"

run_one() {  # NAME DIR SETUP LABEL BROADPHASE: one kneesim run, its wall time into DIR/LABEL.wall
  local name=$1 dir=$2 setup=$3 label=$4 broadphase=$5 start end status
  start=$(date +%s%N)
  (cd "$dir" && timeout "${KNEESIM_RUN_TIMEOUT:-200}" "$kneesim" run "$setup" --broadphase "$broadphase" \
    --results-dir "results_$label") >"$dir/$label.log" 2>&1
  status=$?
  end=$(date +%s%N)
  echo $(( (end - start) / 1000000 )) >"$dir/$label.wall"
  printf '%-10s %-9s exit %d  wall %8d ms  %s\n' "$name" "$label" "$status" "$(cat "$dir/$label.wall")" \
    "$(grep -E 'broadphase|^done' "$dir/$label.log" | tr '\n' ' ')" | tee -a "$log"
}

# NAME DIR: DIR/forward_setup.xml with both broadphases, and both again at a 100x tighter integrator
# tolerance; the CPU-GPU difference is judged against the CPU run's own integration error.
run_case() {
  local name=$1 dir=$2 forces
  sed -E 's|<integrator_error_tolerance>([^<]*)</integrator_error_tolerance>|<integrator_error_tolerance>'"${KNEESIM_TIGHT_TOLERANCE:-1e-7}"'</integrator_error_tolerance>|' \
    "$dir/forward_setup.xml" >"$dir/forward_setup_tight.xml"
  run_one "$name" "$dir" forward_setup.xml cpu cpu
  run_one "$name" "$dir" forward_setup.xml gpu gpu
  run_one "$name" "$dir" forward_setup_tight.xml cpu-tight cpu
  run_one "$name" "$dir" forward_setup_tight.xml gpu-tight gpu
  forces=$(cd "$dir/results_cpu" && ls ./*_forces.sto | head -1)
  local prefixes=(--prefix knee_contact --prefix tf_contact --prefix pf_contact)
  python3 "$root/bench/gpu/compare_forward.py" "$dir/results_cpu/$forces" "$dir/results_gpu/$forces" \
    --reference "$dir/results_cpu-tight/$forces" "${prefixes[@]}" >"$out/compare_$name.txt" 2>&1
  echo "--- at the tight tolerance (the CPU-GPU difference shrinks with the integration error; 1e-3 of each peak):" \
    >>"$out/compare_$name.txt"
  python3 "$root/bench/gpu/compare_forward.py" "$dir/results_cpu-tight/$forces" "$dir/results_gpu-tight/$forces" \
    "${prefixes[@]}" --rtol 1e-3 >>"$out/compare_$name.txt" 2>&1
  echo "$name: $(grep -m1 '^largest' "$out/compare_$name.txt"); tight: $(grep '^largest' "$out/compare_$name.txt" | tail -1 | sed 's/^largest relative //')" | tee -a "$log"
  echo "$name: CPU/GPU wall-time ratio $(python3 -c "print(round($(cat "$dir/cpu.wall") / max(1, $(cat "$dir/gpu.wall")), 2), 'at the setup tolerance,', round($(cat "$dir/cpu-tight.wall") / max(1, $(cat "$dir/gpu-tight.wall")), 2), 'at the tight one')")" | tee -a "$log"
}

echo "== forward simulations (CPU contact on $nproc_all threads)" | tee -a "$log"
python3 examples/knee_compression/make_case.py dm .deps/data/tka-grand-challenge-DM/DM.osim "$work/dm" | tee -a "$log"
run_case dm "$work/dm"
for size in ${KNEESIM_KNEE_SIZES:-0.5 0.15}; do
  "$pkg/bin/kneesim_make_knee" "$work/knee-$size/model" --element-size "$size" | tail -4 | tee -a "$log"
  python3 examples/knee_compression/make_case.py generated "$work/knee-$size/model/generated_knee.osim" \
    "$work/knee-$size" --final-time 0.1 --visualization-interval 0 | tee -a "$log"
  run_case "knee-$size" "$work/knee-$size"
done

if [ "${KNEESIM_BENCH:-1}" = 1 ] && [ -x "$pkg/bin/gpu_contact_bench" ]; then
  echo "== gpu_contact_bench (CPU 1 and $nproc_all threads against the GPU)" | tee -a "$log"
  timeout 300 "$pkg/bin/gpu_contact_bench" --threads "1,$nproc_all" ${KNEESIM_BENCH_ARGS:-} --json "$out/gpu_bench.json" >"$out/bench.log" 2>&1
  tail -14 "$out/bench.log" | tee -a "$log"
fi

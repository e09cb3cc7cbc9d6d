#!/usr/bin/env bash
# Builds the framework, io, functions, geometry, model and simulation libraries and their tests with
# AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/), and runs those tests. Any report fails the run.
#   scripts/test-sanitizers.sh          the CI stage (the libraries above and their tests)
#   scripts/test-sanitizers.sh --all    every test of the suite (about 3x the time of a plain run)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh >/dev/null

targets=(framework_tests io_tests functions_tests geometry_tests model_tests simulation_tests)
regex='^(framework|io|functions|geometry|model|simulation)_tests:'
if [[ "${1:-}" == "--all" ]]; then targets=(all); regex='.'; fi

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# GCC 12 reports -Warray-bounds (SimTK::Rotation's constructors) and -Wmaybe-uninitialized (std::regex) only on the
# instrumented code, where they are false positives; the plain build keeps both warnings as errors.
flags+=" -Wno-array-bounds -Wno-maybe-uninitialized"
# CUDA stays out: the sanitizers do not instrument device code, and CI has no GPU.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNEESIM_BUILD_BENCH=OFF -DCMAKE_CUDA_COMPILER=OFF \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Open MPI's own allocations live to exit (scripts/lsan-openmpi.supp); its plugins stay loaded so they can be named.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-openmpi.supp"
export OMPI_MCA_mca_base_component_disable_dlclose=1
mpi='^batch_(mpi|engines)_tests:'
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -R "$regex" -E "$mpi"
# The MPI tests (in --all): Open MPI's leaks are suppressed by library name, which needs whole allocation stacks.
if [[ "${1:-}" == "--all" ]]; then
  ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -R "$mpi"
fi

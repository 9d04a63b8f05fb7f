#!/usr/bin/env bash
# Set up, build (warnings are errors) and run the whole test suite; then build the tests
# again with AddressSanitizer + UndefinedBehaviorSanitizer and run them once more (the SDK
# install-and-build test runs in the first pass only: it builds an uninstrumented plugin); then
# build the readers' libFuzzer targets (build-fuzz/, clang) and run each for a short fixed
# budget (20000 inputs from seed 1, at most 60 s each), a smoke run (the long runs are recorded
# in docs/validation.md, "Fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
jobs="$(nproc)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DWHIRL_WERROR=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
if [ "${WHIRL_SKIP_SANITIZERS:-0}" != "1" ]; then
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWHIRL_WERROR=ON \
        -DWHIRL_SANITIZE=ON -DWHIRL_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE "slow|sdk"
fi
if [ "${WHIRL_SKIP_FUZZ:-0}" != "1" ]; then
  mkdir -p build-fuzz/logs
  for target in model isolator deck study; do
    log="build-fuzz/logs/ci-$target.log"
    # a fixed seed and run count from the checked-in corpus: the same inputs on every run, so
    # the smoke run cannot fail by chance (long, random runs: scripts/fuzz.sh by hand)
    rm -rf "build-fuzz/corpus/$target"
    if ! WHIRL_FUZZ_JOBS="$jobs" scripts/fuzz.sh "$target" "${WHIRL_FUZZ_SECONDS:-60}" -seed=1 \
           -runs="${WHIRL_FUZZ_RUNS:-20000}" >"$log" 2>&1; then
      tail -n 80 "$log"
      echo "fuzz: target $target found an input (build-fuzz/artifacts/$target/; log $log)" >&2
      exit 1
    fi
    echo "fuzz: $target $(grep -m1 -o 'Done [0-9]* runs in [0-9]* second(s)' "$log"), nothing found"
  done
fi

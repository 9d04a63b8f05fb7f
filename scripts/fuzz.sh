#!/usr/bin/env bash
# Runs one libFuzzer target of the readers for SECONDS (tests/fuzz/README.md):
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer flags...]     TARGET: model isolator deck study
# Builds the target first if needed, in build-fuzz/ (clang, -DWHIRL_FUZZ=ON: only the kernel
# sources the readers need, with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer).
# The corpus grows in build-fuzz/corpus/TARGET/ (seeded from tests/fuzz/corpus/TARGET/);
# crashes, leaks, timeouts and out-of-memory inputs go to build-fuzz/artifacts/TARGET/.
# Exit status: 0 if nothing was found, non-zero otherwise. A saved input replays with
#   build-fuzz/bin/fuzz_TARGET build-fuzz/artifacts/TARGET/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer flags...] (TARGET: model isolator deck study)" >&2
  exit 2
fi
target="$1" seconds="$2"
shift 2
case "$target" in
  model) max_len=16384 ;;     # the largest seed (tonnesen_lund.toml) is ~10 kB
  isolator) max_len=8192 ;;
  deck) max_len=8192 ;;       # the largest seed deck is ~5 kB
  study) max_len=4096 ;;
  *) echo "fuzz.sh: unknown target '$target' (model isolator deck study)" >&2; exit 2 ;;
esac
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DWHIRL_FUZZ=ON -DCMAKE_CXX_COMPILER="${WHIRL_FUZZ_CXX:-clang++}" \
        -DCMAKE_BUILD_TYPE=Debug >/dev/null
fi
cmake --build "$build" -j"${WHIRL_FUZZ_JOBS:-1}" --target "fuzz_$target"
mkdir -p "$build/corpus/$target" "$build/artifacts/$target"
# -timeout: seconds one input may take (the readers take microseconds; a hang is a finding);
# -rss_limit_mb: an input that makes a reader allocate more is a finding (issue 17 item 3).
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  "$build/bin/fuzz_$target" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=2048 -dict="tests/fuzz/$target.dict" -artifact_prefix="$build/artifacts/$target/" \
    -print_final_stats=1 "$@" "$build/corpus/$target" "tests/fuzz/corpus/$target"

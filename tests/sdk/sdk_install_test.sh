#!/usr/bin/env bash
# SDK test of an installation without the test packages (issue 14 item 6): configure a scratch
# build with -DWHIRL_BUILD_TESTS=OFF -DWHIRL_BUILD_BENCHMARKS=OFF in which GoogleTest and Google
# Benchmark cannot be found (CMAKE_DISABLE_FIND_PACKAGE_*: a find_package of either, REQUIRED or
# not, fails or finds nothing), build what it installs (the libraries, the plugins, `whirl` and
# `whirl-bearing-table`: its default target), install it, and build both out-of-tree examples
# (the bearing plugin tests/bearings/sdk_example and the analysis plugin
# tests/sdk/analysis_example) against that installation and run them with its `whirl`.
# Compiles the kernel, the plugins and the program once more, unoptimised (-O0, no debug
# information: this is a packaging test, and -O0 compiles in a fraction of the Release time;
# the two example runs are small).
# usage: sdk_install_test.sh <whirl source dir> <work dir>
set -euo pipefail
src=$1 work=$2
jobs=${WHIRL_SDK_TEST_JOBS:-$(nproc)}
rm -rf "$work"
mkdir -p "$work"
build="$work/build" prefix="$work/prefix"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DWHIRL_BUILD_TESTS=OFF -DWHIRL_BUILD_BENCHMARKS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON --no-warn-unused-cli > "$work/configure.log"
if grep -Eq '^(GTest_DIR|GTEST_[A-Z_]*|benchmark_DIR):' "$build/CMakeCache.txt"; then
  echo "the build without tests looked for GoogleTest or Google Benchmark:" >&2
  grep -E '^(GTest_DIR|GTEST_[A-Z_]*|benchmark_DIR):' "$build/CMakeCache.txt" >&2
  exit 1
fi
start=$(date +%s)
cmake --build "$build" -j"$jobs" > "$work/build.log"
echo "scratch build (libraries, plugins, whirl): $(( $(date +%s) - start )) s with -j$jobs"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -x "$prefix/bin/whirl"
test -f "$prefix/lib/cmake/Whirl/WhirlConfig.cmake"
if find "$prefix" -iname '*gtest*' -o -iname '*benchmark*' | grep -q .; then
  echo "the installation holds test files:" >&2
  find "$prefix" -iname '*gtest*' -o -iname '*benchmark*' >&2
  exit 1
fi
whirl="$prefix/bin/whirl"

# the bearing plugin: listed, and the same critical speeds as linear bearings of its centring stiffness
bearing="$src/tests/bearings/sdk_example"
cmake -S "$bearing" -B "$work/bearing" -DCMAKE_PREFIX_PATH="$prefix" > "$work/bearing-configure.log"
cmake --build "$work/bearing" > "$work/bearing-build.log"
"$whirl" plugins --plugin-dir "$work/bearing/plugins" > "$work/plugins.txt"
grep -q "example_squeeze_film_damper - SDK example" "$work/plugins.txt"
"$whirl" run "$bearing/model.toml" -c "$bearing/study.ini" --plugin-dir "$work/bearing/plugins" -o "$work/run-bearing" \
  > "$work/run-bearing.log"
"$whirl" run "$bearing/model_linear.toml" -c "$bearing/study.ini" -o "$work/run-linear" > "$work/run-linear.log"
diff "$work/run-bearing/critical_speeds.csv" "$work/run-linear/critical_speeds.csv"

# the analysis plugin: listed, run from its study, its numbers against static_loads
analysis="$src/tests/sdk/analysis_example"
cmake -S "$analysis" -B "$work/analysis" -DCMAKE_PREFIX_PATH="$prefix" > "$work/analysis-configure.log"
cmake --build "$work/analysis" > "$work/analysis-build.log"
"$whirl" analyses --plugin-dir "$work/analysis/plugins" > "$work/analyses.txt"
grep -q '^\[bearing_load_margin\]' "$work/analyses.txt"
"$whirl" run "$src/models/tonnesen_lund/model.toml" -c "$analysis/study.ini" --plugin-dir "$work/analysis/plugins" \
  -o "$work/run-analysis" > "$work/run-analysis.log"
awk -F, -v caps=250,200 -f "$src/tests/sdk/check_margins.awk" "$work/run-analysis/static_loads.csv" \
  "$work/run-analysis/bearing_load_margin.csv"
echo "SDK without test packages: configured, built, installed into $prefix; both examples built and run against it"

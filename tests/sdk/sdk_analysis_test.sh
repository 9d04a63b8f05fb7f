#!/usr/bin/env bash
# SDK test of an out-of-tree ANALYSIS plugin: install this build into a temporary prefix, check
# that the installed CMake package exports whirl::rotor with its include directories and the
# C++17 requirement, build analysis_example/ (`bearing_load_margin`, links whirl::rotor) against
# the INSTALLED Whirl with find_package(Whirl), list it with the installed `whirl analyses`, run
# it from a study next to the built-in static_loads and check its numbers against that table
# (load / capacity, to 1e-12), then run the analysis contract suite over it.
# usage: sdk_analysis_test.sh <whirl build dir> <whirl source dir> <work dir> <test_contract>
set -euo pipefail
build=$1 src=$2 work=$3 contract=$4
here="$src/tests/sdk"
example="$here/analysis_example"
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

# the exported targets: whirl::rotor with its headers and cxx_std_17, and a consumer that asks
# for C++14 gets C++17 from it
targets="$prefix/lib/cmake/Whirl/WhirlTargets.cmake"
grep -A4 'set_target_properties(whirl::rotor PROPERTIES' "$targets" | grep -q 'INTERFACE_COMPILE_FEATURES "cxx_std_17"'
grep -A4 'set_target_properties(whirl::rotor PROPERTIES' "$targets" | grep -q 'INTERFACE_INCLUDE_DIRECTORIES "${_IMPORT_PREFIX}/include'
test -f "$prefix/include/whirl/rotor/RotorSystem.hpp"
mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(whirl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)  # whirl::rotor must raise this to 17
find_package(Whirl 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE whirl::rotor)
CMAKE
cat > "$work/consumer/main.cpp" <<'CPP'
#include <iostream>
#include "whirl/rotor/RotorSystem.hpp"
static_assert(__cplusplus >= 201703L, "whirl::rotor did not carry its C++17 requirement");
int main() { std::cout << "kernel ABI " << whirl::kKernelAbiVersion << "\n"; }
CPP
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer.log"
cmake --build "$work/consumer/build" >> "$work/consumer.log"
"$work/consumer/build/consumer"

# the plugin, built against the installed SDK
cmake -S "$example" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
plugins="$work/example/plugins"
test -f "$plugins/whirl_bearing_load_margin.so"
whirl="$prefix/bin/whirl"

# listed like a built-in analysis
"$whirl" analyses --plugin-dir "$plugins" > "$work/analyses.txt"
grep -q '^\[bearing_load_margin\] - SDK example' "$work/analyses.txt"
grep -q '^\[static_loads\]' "$work/analyses.txt"
"$whirl" analyses bearing_load_margin --plugin-dir "$plugins" > "$work/analysis.txt"
cat "$work/analysis.txt"
grep -q "file: $plugins/whirl_bearing_load_margin.so" "$work/analysis.txt"
grep -q '^    capacity  *reals' "$work/analysis.txt"
grep -q 'tables: bearing_load_margin (report)' "$work/analysis.txt"

# run from a study file, in the model's units and in SI
model="$src/models/tonnesen_lund/model.toml"
"$whirl" run "$model" -c "$example/study.ini" --plugin-dir "$plugins" -o "$work/run" > "$work/run.log"
cat "$work/run.log"
grep -q 'Bearing static load margins' "$work/run.log"
grep -q 'warning: bearing B2 is loaded beyond its static capacity' "$work/run.log"
awk -F, -v caps=250,200 -f "$here/check_margins.awk" "$work/run/static_loads.csv" "$work/run/bearing_load_margin.csv"
grep -q '"bearing_load_margin"' "$work/run/results.json"
"$whirl" run "$model" -c "$example/study.ini" --plugin-dir "$plugins" --units si -o "$work/run-si" > "$work/run-si.log"
awk -F, -v caps=1112.055403815125,889.6443230521 -f "$here/check_margins.awk" \
  "$work/run-si/static_loads.csv" "$work/run-si/bearing_load_margin.csv"
# a bad setting is an input error before anything runs
if "$whirl" run "$model" -c "$example/study.ini" --plugin-dir "$plugins" --set bearing_load_margin.capacity=1,2,3 \
     -o "$work/run-bad" > "$work/run-bad.log" 2>&1; then
  echo "capacity with 3 values for 2 bearings was accepted" >&2
  exit 1
fi
grep -q 'bearing_load_margin.capacity has 3 values; valid: 1 (every bearing) or 2' "$work/run-bad.log"

# the analysis contract suite over the third-party key
WHIRL_PLUGIN_PATH="$plugins" WHIRL_CONTRACT_CASES="$example/contract_cases.toml" \
  "$contract" --gtest_filter='*bearing_load_margin*' --gtest_brief=0
echo "SDK analysis example: built against $prefix, listed, run from a study, checked, contract passed"

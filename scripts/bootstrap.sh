#!/usr/bin/env bash
# Installs (with apt-get) every Debian package Whirl needs that is not installed yet.
# Safe to run repeatedly; needs root (or sudo) only when something is missing.
set -euo pipefail
packages=(g++ make cmake libeigen3-dev libboost-dev libboost-program-options-dev libsundials-dev
          libgtest-dev libgmock-dev libtomlplusplus-dev libbenchmark-dev gnuplot-nox
          nlohmann-json3-dev libspectra-dev chromium
          clang libclang-rt-14-dev)  # the fuzz targets: clang++ -fsanitize=fuzzer (libclang-rt-14-dev
                                     # holds libclang_rt.fuzzer; clang-14 only recommends it)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi
echo "bootstrap: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Records the golden outputs: runs every case of tests/golden/cases.txt with the given whirl
# executable (from the source root) and keeps, in tests/golden/NAME/, the case's whole output
# folder and its stdout (stdout.txt). The case's own output path is written as {out}, the build
# tree as {build}, so the files do not depend on where they were made. Run it only at a commit
# whose numbers are the reference (see tests/golden/README.md).
# usage: tests/golden/record.sh build/bin/whirl [CASE...]
set -euo pipefail
whirl=$(realpath "$1"); shift
cd "$(dirname "$0")/../.."
build=$(realpath "$(dirname "$whirl")/..")
scratch=$(mktemp -d /tmp/whirl-golden.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  name=${line%%:*}
  args=${line#*: }
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$name"; then continue; fi
  out="$scratch/$name"
  mkdir -p "$out"
  # shellcheck disable=SC2086
  "$whirl" ${args//\{out\}/$out} > "$out/stdout.txt"
  find "$out" -type f \( -name '*.svg' -o -name '*.png' -o -name '*.pdf' \) -delete
  find "$out" -type f -print0 | xargs -0 sed -i -e "s|$out|{out}|g" -e "s|$build|{build}|g"
  rm -rf "tests/golden/$name"
  cp -r "$out" "tests/golden/$name"
  echo "recorded $name ($(find "tests/golden/$name" -type f | wc -l) files)"
done < tests/golden/cases.txt

#!/usr/bin/env bash
# Runs the progress-bar tests where no pseudo-terminal can be opened, as in a container or
# chroot without /dev/pts: a private mount namespace with an empty tmpfs over /dev/pts (so
# posix_openpt fails). The terminal test must be skipped with its reason, not fail, and the
# other progress tests must still pass.
# usage: no_pty_test.sh TEST_FIGURES_EXECUTABLE
# Exit 77 (CTest SKIP_RETURN_CODE) when this machine cannot make such a namespace (not root,
# no unshare, mounting not permitted).
set -uo pipefail
exe="$1"
if ! command -v unshare >/dev/null 2>&1; then
  echo "unshare not found: cannot hide /dev/pts"; exit 77
fi
if ! unshare -m --propagation private sh -c 'mount -t tmpfs none /dev/pts' >/dev/null 2>&1; then
  echo "cannot make a mount namespace without /dev/pts here (needs root or CAP_SYS_ADMIN)"; exit 77
fi
out="$(unshare -m --propagation private sh -c \
  'mount -t tmpfs none /dev/pts && exec "$0" --gtest_filter="Progress.*" --gtest_color=no' "$exe" 2>&1)"
rc=$?
printf '%s\n' "$out"
fail() { echo "FAIL: $*"; exit 1; }
[ "$rc" -eq 0 ] || fail "the progress tests exit $rc without a pseudo-terminal (want 0: skip, not fail)"
grep -q '^\[  SKIPPED \] Progress.DrawsOnStderrWhenItIsATerminal' <<<"$out" ||
  fail "Progress.DrawsOnStderrWhenItIsATerminal was not skipped"
grep -q 'no pseudo-terminal can be opened here' <<<"$out" || fail "the skip does not say why"
grep -q '^\[  PASSED  \] [1-9]' <<<"$out" || fail "the other progress tests did not run"
echo "OK: the terminal test skips without a pseudo-terminal; the others pass"

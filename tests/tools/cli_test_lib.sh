# Shared by the command-line tests: sourced after `B=boomerang SRC=repo`. Gives a scratch
# folder $W (removed on exit), the ok/fail counters and expect_bad.
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
fails=0
ok() { echo "ok    $1"; }
fail() { echo "FAIL  $1"; fails=$((fails+1)); }
# expect_bad NAME FRAGMENT ARGS...: boomerang ARGS exits 2 with FRAGMENT in its output.
expect_bad() {
  local name=$1 fragment=$2; shift 2
  "$B" "$@" >"$W/out" 2>&1; local rc=$?
  if [[ $rc == 2 ]] && grep -qF -- "$fragment" "$W/out"; then ok "$name"
  else fail "$name: exit $rc, output: $(head -c 400 "$W/out")"; fi
}
# finish: prints the tally and exits non-zero on any failure.
finish() {
  if [[ $fails -gt 0 ]]; then echo "$fails failed"; exit 1; fi
  echo "all passed"
}

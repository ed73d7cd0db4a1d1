#!/usr/bin/env bash
# The README's test command: set up, build, run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
rc=0
ctest --test-dir build --output-on-failure -j "$(nproc)" || rc=$?
# Tests that ran nothing (no data pack, no golden for this EGL backend), and why.
log=build/Testing/Temporary/LastTest.log
if [[ -f $log ]] && grep -q "BOOMERANG_SKIPPED: " "$log"; then
  echo "Skipped, and why:"
  grep -h "BOOMERANG_SKIPPED: " "$log" | sed 's/^.*BOOMERANG_SKIPPED: /  /' | sort | uniq -c
fi
exit $rc

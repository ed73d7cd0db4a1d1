#!/usr/bin/env bash
# Ground map files on the command line: --map-out writes one, --map-in flies on it, and a
# truncated, other-version or missing file is a clear error (exit 2) naming the file.
set -u
B=$1
SRC=$2
source "$(dirname "$0")/cli_test_lib.sh"
S=$SRC/data/scenarios/no_gps_from_start.yaml
# 40 s: the climb to 80 m maps the ground under the take-off point.
if "$B" fly "$S" --out "$W/a" --set duration_s=40 --quiet --map-out "$W/home.map"; then
  [[ -s $W/home.map ]] && ok "writes the map" || fail "no map file"
  head -c 8 "$W/home.map" | grep -q BMRGMAP && ok "map magic" || fail "map magic"
  [[ -s $W/a/vision.csv ]] && ok "writes vision.csv" || fail "no vision.csv"
  if "$B" fly "$S" --out "$W/b" --set duration_s=5 --quiet --map-in "$W/home.map"; then ok "flies on a loaded map"
  else fail "--map-in of a good map failed"; fi
  size=$(stat -c %s "$W/home.map")
  head -c $((size / 2)) "$W/home.map" >"$W/truncated.map"
  expect_bad "truncated map" "truncated.map" fly "$S" --out "$W/c" --set duration_s=5 --map-in "$W/truncated.map"
  expect_bad "truncated map says so" "truncated" fly "$S" --out "$W/c" --set duration_s=5 --map-in "$W/truncated.map"
  cp "$W/home.map" "$W/v9.map"; printf '\x09' | dd of="$W/v9.map" bs=1 seek=8 conv=notrunc status=none
  expect_bad "other-version map" "version 9, this build reads version 2" fly "$S" --out "$W/c" --set duration_s=5 --map-in "$W/v9.map"
  expect_bad "missing map" "no/such.map" fly "$S" --out "$W/c" --set duration_s=5 --map-in "$W/no/such.map"
  expect_bad "map without a camera" "camera" fly "$SRC/data/scenarios/hover.yaml" --out "$W/c" --set duration_s=5 --map-in "$W/home.map"
else
  fail "fly with --map-out failed"
fi
echo "$((fails == 0 ? 1 : 0)) passed, $fails failed"
exit $((fails > 0))

#!/usr/bin/env bash
# boomerang_check_layer (cmake/BoomerangTargets.cmake) refuses a bottom layer that links
# the layer above it, and accepts the layering the other way round.
set -u
src=$(cd "$(dirname "$0")/layer_check" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
if cmake -S "$src" -B "$tmp/ok" >"$tmp/ok.log" 2>&1; then
  echo "ok    a top layer linking the bottom one configures"
else
  echo "FAIL  the allowed layering failed to configure:"; cat "$tmp/ok.log"; fails=$((fails + 1))
fi
if cmake -S "$src" -B "$tmp/broken" -DBREAK=ON >"$tmp/broken.log" 2>&1; then
  echo "FAIL  a bottom layer linking the top one configured"; fails=$((fails + 1))
elif grep -q "layering: boomerang_bottom (bottom) links boomerang_top" "$tmp/broken.log"; then
  echo "ok    a bottom layer linking the top one fails the configure step, naming both"
else
  echo "FAIL  the configure step failed for another reason:"; cat "$tmp/broken.log"; fails=$((fails + 1))
fi
echo "$((2 - fails)) passed, $fails failed"
exit $((fails > 0))

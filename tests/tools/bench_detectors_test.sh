#!/usr/bin/env bash
# `boomerang bench-detectors` end to end: the files it writes, the same counts, tracks
# and drifts on a second run, the known answer of a 90-degree rotation, an external pair
# with its homography in both file formats, and bad input (exit 2 with a message).
set -u
B=$1
SRC=$2
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
fails=0
ok() { echo "ok    $1"; }
fail() { echo "FAIL  $1"; fails=$((fails+1)); }
expect_bad() {  # name, expected message fragment, args...
  local name=$1 fragment=$2; shift 2
  "$B" bench-detectors "$@" >"$W/out" 2>&1; local rc=$?
  if [[ $rc == 2 ]] && grep -qF -- "$fragment" "$W/out"; then ok "$name"
  else fail "$name: exit $rc, output: $(head -c 300 "$W/out")"; fi
}
small() { "$B" bench-detectors --world generated --detectors FAST,ORB --families rotation,noise --quick --quiet "$@"; }

if small --out "$W/a" && small --out "$W/b"; then
  for f in table.csv table.md pairs.csv summary.json repeatability_vs_rotation.png tracked_vs_rotation.png \
           time_vs_keypoints.png; do
    [[ -s $W/a/$f ]] && ok "writes $f" || fail "no $f"
  done
  # table.csv: 2 detectors x (rotation, noise, the world's all, all) + the header.
  [[ $(wc -l <"$W/a/table.csv") == 9 ]] && ok "one row per detector and family" \
    || fail "table.csv has $(wc -l <"$W/a/table.csv") lines"
  # Everything but the times (table.csv 16-17, pairs.csv 25-26) is the same on a second run.
  cmp -s <(cut -d, -f1-15,18 "$W/a/table.csv") <(cut -d, -f1-15,18 "$W/b/table.csv") \
    && cmp -s <(cut -d, -f1-24 "$W/a/pairs.csv") <(cut -d, -f1-24 "$W/b/pairs.csv") \
    && ok "same counts, tracks and drifts on a second run" || fail "a second run differs"
  # A rendered 90-degree rotation of a square frame is a pixel permutation but for a grey
  # level here and there (the GPU's texture filtering): FAST finds all but a handful.
  t=$(grep '^FAST,generated,rotation,"90 deg"' "$W/a/pairs.csv" | cut -d, -f10)
  awk -v t="$t" 'BEGIN { exit !(t >= 99.9) }' && ok "FAST tracks >= 99.9 % over the 90-degree rotation" \
    || fail "FAST at 90 deg: '$t'"
  grep -q '| Name of values | FAST | 2017 | ORB | 2017 |' "$W/a/table.md" && ok "table.md in the paper's layout" \
    || fail "table.md lacks the Table 4 header"
else
  fail "bench-detectors failed"
fi

# An external pair: a frame and itself, H the identity, as Oxford text and OpenCV XML.
if "$B" render --world generated --pose 0,0,300,0,0,1.5708 --camera "$SRC/data/cameras/imx219_512x512.yaml" \
     --no-distortion --out "$W/f.png" >/dev/null; then
  printf '1 0 0\n0 1 0\n0 0 1\n' >"$W/H1to1p"
  cat >"$W/H.xml" <<'XML'
<?xml version="1.0"?>
<opencv_storage>
<H type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt><data>1. 0. 0. 0. 1. 0. 0. 0. 1.</data></H>
</opencv_storage>
XML
  for h in H1to1p H.xml; do
    if "$B" bench-detectors --pair "$W/f.png" "$W/f.png" --homography "$W/$h" --detectors STAR --out "$W/e" --quiet; then
      t=$(grep '^STAR,external,external' "$W/e/table.csv" | cut -d, -f7)
      [[ $t == 100.000 ]] && ok "external pair, H as $h" || fail "external pair with $h: tracked '$t'"
    else
      fail "external pair with $h failed"
    fi
  done
else
  fail "render failed"
fi

expect_bad "unknown detector" "unknown detector 'BLOB'" --detectors FAST,blob --out "$W/x"
expect_bad "unknown family" "pairs.families: 'zoom' is not one of: rotation" --world generated --families zoom --detectors FAST --out "$W/x"
expect_bad "pair without H" "--pair needs --homography" --pair "$W/f.png" "$W/f.png" --out "$W/x"
expect_bad "missing H file" "/no/such/H: cannot open file" --pair "$W/f.png" "$W/f.png" --homography /no/such/H --out "$W/x"
expect_bad "missing image" "/no/such.png: cannot read the image" --pair /no/such.png "$W/f.png" --homography "$W/H1to1p" --out "$W/x"
expect_bad "unknown world" "nosuchworld" --world nosuchworld --out "$W/x"
echo "$((fails == 0 ? 1 : 0)) passed, $fails failed"
exit $((fails > 0))

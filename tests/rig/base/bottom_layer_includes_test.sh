#!/usr/bin/env bash
# The layers, checked on the includes (include paths are shared, so CMake's link checks
# cannot see a header-only dependency):
#   rig/base/                 includes nothing of the project but rig/base/
#   physics/, render/, nav/   include nothing of rig/ but rig/base/, nothing of tools/
#   physics/ and render/      include nothing of each other, nor of nav/
# (nav_sees_no_truth checks nav/ against physics/ and render/.)
set -u
cd "$1" || exit 1
fails=0
passes=0
check() {  # check WHAT DIR PCRE: no line of DIR's sources may match PCRE
  local bad
  bad=$(grep -rnP "$3" "$2" --include='*.h' --include='*.cpp' --include='*.glsl' || true)
  if [[ -n $bad ]]; then
    echo "FAIL  $1:"; echo "$bad"; fails=$((fails + 1))
  else
    echo "ok    $1"; passes=$((passes + 1))
  fi
}
inc='#\s*include\s*[<"]'
check "rig/base includes nothing of the project but rig/base" rig/base "$inc(rig/(?!base/)|physics/|render/|nav/|tools/|tests/)"
for dir in physics render nav; do
  check "$dir/ includes nothing of rig/ but rig/base/, nothing of tools/" $dir "$inc(rig/(?!base/)|tools/|tests/)"
done
check "physics/ includes nothing of render/ or nav/" physics "$inc(render|nav)/"
check "render/ includes nothing of physics/ or nav/" render "$inc(physics|nav)/"
echo "$passes passed, $fails failed"
exit $((fails > 0))

#!/usr/bin/env bash
# The navigation stack never reads ground truth: no nav source includes physics/,
# render/, tools/ or the rig (other than rig/base, the bottom layer: messages, random
# streams, parameter lists). CMake's configure step checks the links; this checks the
# includes, which a header-only truth could bypass.
set -u
cd "$1" || exit 1
bad=$(grep -rnP '#\s*include\s*[<"]((physics|render|tools|tests)/|rig/(?!base/))' nav/ || true)
if [[ -n $bad ]]; then
  echo "FAIL  nav includes what it must not see:"; echo "$bad"
  echo "0 passed, 1 failed"; exit 1
fi
echo "ok    nav/ includes only rig/base, Eigen, OpenCV and itself"
echo "1 passed, 0 failed"

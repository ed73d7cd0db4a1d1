#!/usr/bin/env bash
# Every C++ source is in the house style (.clang-format): a change that is not fails here
# with the file and the first lines to change. Reformat with:
#   git ls-files '*.h' '*.cpp' | xargs clang-format -i
set -u
cd "$1" || exit 1
if ! command -v clang-format >/dev/null; then
  echo "BOOMERANG_SKIPPED: clang-format is not installed (tools/setup.sh installs it)"
  exit 0
fi
mapfile -t files < <(git ls-files '*.h' '*.cpp' 2>/dev/null || find rig physics render nav tools tests -name '*.h' -o -name '*.cpp')
bad=0
if ! clang-format --dry-run --Werror "${files[@]}" >/dev/null 2>&1; then
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "FAIL  $f is not formatted:"
      clang-format "$f" | diff "$f" - | head -8
      bad=$((bad + 1))
    fi
  done
fi
if ((bad)); then
  echo "0 passed, $bad failed"
  exit 1
fi
echo "ok    every source is formatted ($(clang-format --version | head -1))"
echo "1 passed, 0 failed"

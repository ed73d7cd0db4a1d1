#!/usr/bin/env bash
# docs/parameters.md is what `boomerang params` prints from the parameter lists in the
# code: a key, unit, range or default changed in a list and not in the docs fails here.
set -u
B=$1
SRC=$2
if diff -u "$SRC/docs/parameters.md" <("$B" params) >/tmp/params_doc.diff; then
  echo "ok    docs/parameters.md matches the parameter lists"
  echo "1 passed, 0 failed"
  exit 0
fi
echo "FAIL  docs/parameters.md differs from \`boomerang params\` (regenerate: ./build/tools/boomerang params > docs/parameters.md):"
head -40 /tmp/params_doc.diff
echo "0 passed, 1 failed"
exit 1

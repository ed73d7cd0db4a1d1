#!/usr/bin/env bash
# Memory stays flat over a Monte Carlo run: the peak RSS of 50 trials is within 10 % of
# that of 10 (each trial frees what it built: world, renderer, map, trajectory). The peak
# is getrusage's ru_maxrss, written to run.json.
set -u
B=$1
SRC=$2
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
S=$SRC/tests/data/trials_small.yaml
"$B" trials "$S" -n 10 --quiet --out "$W/10" || { echo "FAIL  10 trials"; exit 1; }
"$B" trials "$S" -n 50 --quiet --out "$W/50" || { echo "FAIL  50 trials"; exit 1; }
python3 - "$W/10/run.json" "$W/50/run.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["peak_rss_kib"]
b = json.load(open(sys.argv[2]))["peak_rss_kib"]
print(f"peak RSS: 10 trials {a} KiB, 50 trials {b} KiB, ratio {b / a:.3f}")
sys.exit(0 if b <= 1.10 * a else 1)
PY

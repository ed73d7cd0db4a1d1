#!/usr/bin/env bash
# Rewrites the golden state hashes from the current binary. Run it only when the
# simulated path changed on purpose, and say why in the commit that changes the files.
#   data/golden/state_hashes.json         hover, ptp_step, jammer_loiter, manual_hover (no camera)
#   data/golden/camera_state_hashes.json  the camera scenarios, keyed by the EGL backend
#                                         that drew them; other backends' entries are kept
# Usage: tools/update-golden.sh [BINARY] [--camera-only]
# The Autzen scenarios need the data pack on the search path; without it they are left
# out of this backend's entry (and their tests skip).
set -euo pipefail
cd "$(dirname "$0")/.."
B=./build/tools/boomerang
camera_only=0
for arg in "$@"; do
  case $arg in
    --camera-only) camera_only=1 ;;
    *) B=$arg ;;
  esac
done
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

plain=(hover ptp_step jammer_loiter manual_hover)
camera=(return_home_generated no_gps_from_start)
if [[ $("$B" main-scenario) == *return_home_autzen* ]]; then
  camera+=(return_home_autzen return_home_spoofed return_home_autzen_jetson manual_fig1_autzen)
else
  echo "update-golden: no Autzen data pack: return_home_autzen, return_home_spoofed, return_home_autzen_jetson and manual_fig1_autzen are not pinned" >&2
fi
flights=("${camera[@]}")
((camera_only)) || flights+=("${plain[@]}")

# Two flights at a time: the camera flights take minutes each.
pids=()
for s in "${flights[@]}"; do
  "$B" fly "data/scenarios/$s.yaml" --out "$tmp/$s" --seed 1 --quiet &
  pids+=($!)
  if ((${#pids[@]} >= 2)); then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done

python3 - "$tmp" "$camera_only" "${camera[*]}" "${plain[*]}" <<'PY'
import json, os, sys
tmp, camera_only, camera, plain = sys.argv[1], sys.argv[2] == "1", sys.argv[3].split(), sys.argv[4].split()
def entry(s):
    j = json.load(open(f"{tmp}/{s}/summary.json"))
    return j, {"seed": j["seed"], "state_hash": j["state_hash"], "outcome": j["outcome"]}
if not camera_only:
    with open("data/golden/state_hashes.json", "w") as f:
        f.write(json.dumps({s: entry(s)[1] for s in plain}, indent=2) + "\n")
path = "data/golden/camera_state_hashes.json"
goldens = json.load(open(path)) if os.path.exists(path) else {}
backend, pinned = None, {}
for s in camera:
    j, e = entry(s)
    backend = j["camera_backend"]
    pinned[s] = e
goldens[backend] = pinned
with open(path, "w") as f:
    f.write(json.dumps(goldens, indent=2, sort_keys=True) + "\n")
print(f"update-golden: camera goldens for '{backend}': {', '.join(camera)}")
PY
((camera_only)) || cat data/golden/state_hashes.json
cat data/golden/camera_state_hashes.json

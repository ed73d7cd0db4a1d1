#!/usr/bin/env bash
# The command line's contract: bad input exits 2 with a message naming file, line and
# key; a good flight writes its files; the same seed gives the same bytes.
set -u
B=$1
SRC=$2
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
fails=0
expect_bad() {  # name, expected message fragment, args...
  local name=$1 fragment=$2; shift 2
  "$B" "$@" >"$W/out" 2>&1; local rc=$?
  if [[ $rc == 2 ]] && grep -qF -- "$fragment" "$W/out"; then echo "ok    $name"
  else echo "FAIL  $name: exit $rc, output: $(head -c 300 "$W/out")"; fails=$((fails+1)); fi
}
H=$SRC/data/scenarios/hover.yaml
cp "$H" "$W/unknown.yaml"; printf '\nno_such_key_q: 1\n' >>"$W/unknown.yaml"
expect_bad "unknown key" "unknown.yaml:$(wc -l <"$W/unknown.yaml"): key 'no_such_key_q': unknown key" fly "$W/unknown.yaml" --out "$W/o"
printf 'duration_s: 10\nmission: {route: [\n' >"$W/broken.yaml"
expect_bad "broken YAML" "YAML syntax error" fly "$W/broken.yaml" --out "$W/o"
expect_bad "negative mass" "key 'airframe.mass_kg': value -1 out of range" fly "$H" --out "$W/o" --set airframe.mass_kg=-1
expect_bad "rate that does not divide" "does not divide the physics rate" fly "$H" --out "$W/o" --set sensors.gps.rate_hz=3
expect_bad "missing file" "/no/such.yaml: cannot open file" fly /no/such.yaml --out "$W/o"
expect_bad "wrong type" "--set: key 'duration_s': expected a number, got 'long'" fly "$H" --out "$W/o" --set duration_s=long
expect_bad "unknown benchmark" "no benchmark" bench nosuch --help
expect_bad "missing option" "--out" fly "$H"
# YAML keys are unique: a key given twice (here appended at the end, where yaml-cpp would
# silently keep the first) is an error naming both lines.
cp "$H" "$W/twice.yaml"; first=$(grep -n '^duration_s:' "$W/twice.yaml" | cut -d: -f1)
printf '\nduration_s: 5\n' >>"$W/twice.yaml"; second=$(wc -l <"$W/twice.yaml")
expect_bad "duplicate key" "twice.yaml:$second: key 'duration_s': given twice in one mapping, at lines $first and $second" \
  fly "$W/twice.yaml" --out "$W/o"
cp "$H" "$W/section.yaml"; printf '\ncontrol: {profile: paper}\n' >>"$W/section.yaml"
expect_bad "duplicate section" "key 'control': given twice in one mapping" fly "$W/section.yaml" --out "$W/o"
printf 'type: generated\nseed: 3\nseed: 4\n' >"$W/world.yaml"
expect_bad "duplicate key in a world" "world.yaml:3: key 'seed': given twice in one mapping, at lines 2 and 3" \
  fly "$H" --out "$W/o" --set world="$W/world.yaml"
printf 'width: 320\nmount: {p_BC: [0, 0, 0], p_BC: [1, 0, 0]}\n' >"$W/cam.yaml"
expect_bad "duplicate key in a camera" "key 'p_BC': given twice in one mapping" \
  render --world generated --pose 0,0,100,0,0,0 --camera "$W/cam.yaml" --out "$W/f.png"
expect_bad "a nav.vision key out of range" "key 'nav.vision.match_ratio': value 0 out of range: must be in (0, 1]" \
  fly "$H" --out "$W/o" --set nav.vision.match_ratio=0
# The two-computer timing (timing.md): the profile, its file, the link's baud.
expect_bad "an unknown timing profile" "key 'timing.profile': 'gpu' is not one of: ideal, pc, jetson_tx2" \
  fly "$H" --out "$W/o" --set timing.profile=gpu
printf 'name: mine\ndetect_per_mpix_s: -1\n' >"$W/profile.yaml"
expect_bad "a compute profile out of range" "profile.yaml:2: key 'detect_per_mpix_s': value -1 out of range" \
  fly "$H" --out "$W/o" --set timing.profile=pc --set "timing.file=$W/profile.yaml"
expect_bad "a baud the AVR cannot make" "key 'link.baud': the AVR's USART cannot make this rate within 2.5 %" \
  fly "$H" --out "$W/o" --set link.baud=921600

# A pilot's stick timeline (docs/pilot.md): every error names the CSV's file, line and column.
M=$SRC/data/scenarios/manual_hover.yaml
pilot_bad() {  # name, expected fragment, CSV text
  printf '%b' "$3" >"$W/sticks.csv"
  expect_bad "timeline: $1" "$2" fly "$M" --out "$W/o" --set "pilot.timeline=$W/sticks.csv"
}
HDR='t_ns,roll,pitch,yaw,throttle,mode,return\n'
pilot_bad "a missing column" "sticks.csv:1: column 'return': missing" 't_ns,roll,pitch,yaw,throttle,mode\n0,0,0,0,0,altitude\n'
pilot_bad "a time that goes back" "sticks.csv:3: column 't_ns': 5 is not after the previous row's 10" \
  "${HDR}10,0,0,0,0,altitude,0\n5,0,0,0,0,altitude,0\n"
pilot_bad "a stick out of range" "sticks.csv:2: column 'pitch': '1.5' is out of range" "${HDR}0,0,1.5,0,0,altitude,0\n"
pilot_bad "an unknown mode" "sticks.csv:2: column 'mode': unknown mode 'acro'" "${HDR}0,0,0,0,0,acro,0\n"
expect_bad "a gamepad that is not there" "/dev/input/js_none: cannot open the gamepad" \
  fly "$M" --out "$W/o" --set "pilot.timeline=''" --gamepad /dev/input/js_none

# --realtime paces sim time to the wall clock; what is simulated is the same.
"$B" fly "$H" --out "$W/plain" --seed 3 --set duration_s=2 --quiet
t_start=$(date +%s%N)
"$B" fly "$H" --out "$W/rt" --seed 3 --set duration_s=2 --quiet --realtime
wall_ms=$(( ($(date +%s%N) - t_start) / 1000000 ))
if (( wall_ms >= 1900 )) && cmp -s "$W/plain/trajectory.csv" "$W/rt/trajectory.csv"; then echo "ok    --realtime: ${wall_ms} ms for 2 s, the same bytes"
else echo "FAIL  --realtime: ${wall_ms} ms for 2 s of sim, or other bytes"; fails=$((fails+1)); fi

if "$B" fly "$H" --out "$W/a" --seed 3 --set duration_s=12 --quiet && "$B" fly "$H" --out "$W/b" --seed 3 --set duration_s=12 --quiet; then
  for f in summary.json trajectory.csv trajectory.png events.jsonl; do
    [[ -s $W/a/$f ]] && echo "ok    writes $f" || { echo "FAIL  no $f"; fails=$((fails+1)); }
  done
  cmp -s "$W/a/trajectory.csv" "$W/b/trajectory.csv" && cmp -s "$W/a/summary.json" "$W/b/summary.json" \
    && echo "ok    same seed, same bytes" || { echo "FAIL  same seed gave different bytes"; fails=$((fails+1)); }
  "$B" fly "$H" --out "$W/c" --seed 4 --set duration_s=12 --quiet
  cmp -s "$W/a/trajectory.csv" "$W/c/trajectory.csv" && { echo "FAIL  another seed gave the same bytes"; fails=$((fails+1)); } \
    || echo "ok    another seed, other bytes"
else
  echo "FAIL  fly failed"; fails=$((fails+1))
fi
echo "$((fails == 0 ? 1 : 0)) passed, $fails failed"
exit $((fails > 0))

#!/usr/bin/env bash
# `boomerang trials` end to end: the same results.jsonl for --jobs 1, --jobs 2, two
# shards merged, and mpirun -np 2 (an MPI build); a run killed with SIGKILL and resumed
# ends as an uninterrupted one; a replay command reproduces its trial's state_hash; bad
# input exits 2 naming what is wrong, and nothing finished is lost.
set -u
B=$1
SRC=$2
source "$(dirname "$0")/cli_test_lib.sh"
same() {  # name, file a, file b
  if cmp -s "$2" "$3"; then ok "$1"; else fail "$1: $2 and $3 differ"; fi
}
S=$SRC/tests/data/trials_small.yaml
N=6
run() { "$B" trials "$S" -n $N --seed 3 --quiet "$@"; }

run --jobs 1 --out "$W/j1" || fail "--jobs 1 run failed"
[[ $(wc -l <"$W/j1/results.jsonl") == "$N" ]] && ok "one line per trial" || fail "expected $N lines"
for f in summary.json report.png trials.json run.json; do [[ -s $W/j1/$f ]] && ok "writes $f" || fail "no $f"; done
grep -q '"replay":"' "$W/j1/results.jsonl" && ok "lines carry replay commands" || fail "no replay command"
grep -q '"success_rate_wilson95"' "$W/j1/summary.json" && ok "summary has the Wilson interval" || fail "no Wilson interval"

run --jobs 2 --out "$W/j2" || fail "--jobs 2 run failed"
same "--jobs 2 gives the results of --jobs 1" "$W/j1/results.jsonl" "$W/j2/results.jsonl"
same "--jobs 2 gives the summary of --jobs 1" "$W/j1/summary.json" "$W/j2/summary.json"

run --shard 1/2 --out "$W/s1" && run --shard 2/2 --out "$W/s2" || fail "shard runs failed"
[[ $(wc -l <"$W/s1/results.jsonl") == 3 ]] && ok "a shard runs its share" || fail "shard 1/2 ran $(wc -l <"$W/s1/results.jsonl")"
"$B" trials-merge "$W/s1" "$W/s2" --out "$W/merged" || fail "trials-merge failed"
same "two shards merged give the local results" "$W/j1/results.jsonl" "$W/merged/results.jsonl"
same "two shards merged give the local summary" "$W/j1/summary.json" "$W/merged/summary.json"
"$B" trials-merge "$W/s1" --out "$W/half" 2>"$W/out"
grep -q "3 trials missing" "$W/out" && ok "a partial merge says what is missing" || fail "partial merge: $(cat "$W/out")"

if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  mpirun -np 2 "$B" trials "$S" -n $N --seed 3 --quiet --out "$W/mpi" >"$W/out" 2>&1; rc=$?
  if [[ $rc == 2 ]] && grep -q "built without MPI" "$W/out"; then
    ok "mpirun: this build has no MPI and says so (not compared)"
  elif [[ $rc == 0 ]]; then
    same "mpirun -np 2 gives the local results" "$W/j1/results.jsonl" "$W/mpi/results.jsonl"
    [[ -s $W/mpi/rank-1/results.jsonl ]] && ok "each rank keeps its own part" || fail "no rank-1 part"
  elif [[ ! -d $W/mpi/rank-0 && ! -d $W/mpi/rank-1 ]]; then
    # mpirun could not start the ranks at all (a container without what OpenMPI needs):
    # the machine's limit, not boomerang's; say so loudly rather than pass.
    echo "SKIP  mpirun could not start any rank here (exit $rc): $(head -c 300 "$W/out")"
  else
    fail "mpirun run: exit $rc: $(head -c 400 "$W/out")"
  fi
else
  echo "skip  mpirun not installed"
fi

# Killed half-way with SIGKILL, then resumed.
run --jobs 1 --out "$W/killed" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f $W/killed/results.jsonl && $(wc -l <"$W/killed/results.jsonl") -ge 2 ]] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
kept=$(wc -l <"$W/killed/results.jsonl")
if [[ $kept -ge 2 && $kept -lt $N ]]; then ok "killed with $kept of $N trials kept"; else fail "kill came at $kept trials"; fi
run --jobs 2 --resume --out "$W/killed" || fail "--resume failed"
same "killed and resumed gives the uninterrupted results" "$W/j1/results.jsonl" "$W/killed/results.jsonl"
grep -q '"trials_kept": '"$kept" "$W/killed/run.json" && ok "resume ran only the missing trials" || fail "run.json: $(cat "$W/killed/run.json")"

# A line cut short (killed mid-write) is dropped and its trial rerun.
head -n 2 "$W/j1/results.jsonl" >"$W/cut.jsonl"; sed -n 3p "$W/j1/results.jsonl" | head -c 50 >>"$W/cut.jsonl"
mkdir -p "$W/cut"; cp "$W/j1/trials.json" "$W/cut/"; cp "$W/cut.jsonl" "$W/cut/results.jsonl"
run --resume --out "$W/cut" 2>/dev/null || fail "resume after a cut-off line failed"
same "a cut-off last line is rerun" "$W/j1/results.jsonl" "$W/cut/results.jsonl"

# The replay command of trial 4 reproduces its state_hash.
line=$(sed -n 5p "$W/j1/results.jsonl")
replay=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["replay"])' "$line")
want=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["state_hash"])' "$line")
(cd "$W" && eval "$replay --quiet") || fail "replay failed: $replay"
got=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$W/replay/trial-000004/summary.json" 2>/dev/null)
[[ -n $want && $got == "$want" ]] && ok "replay reproduces state_hash $want" || fail "replay hash $got, want $want"

# Bad input: exit 2, a message that names it, nothing finished lost.
before=$(md5sum <"$W/j1/results.jsonl")
expect_bad "an existing run needs --resume" "--resume" trials "$S" -n $N --seed 3 --out "$W/j1"
expect_bad "resume of another run" "another run" trials "$S" -n $N --seed 4 --resume --out "$W/j1"
[[ $(md5sum <"$W/j1/results.jsonl") == "$before" ]] && ok "refused runs leave the results alone" || fail "results changed"
expect_bad "a bad shard" "--shard" trials "$S" -n $N --shard 3/2 --out "$W/bad1"
expect_bad "an unknown trial variable" "trials.vary.gravity" trials "$S" -n 2 --set 'trials.vary.gravity={range: [0, 1]}' --out "$W/bad2"
expect_bad "a reversed range" "trials.vary.wind_speed_mps.range" trials "$S" -n 2 --set 'trials.vary.wind_speed_mps={range: [3, 1]}' --out "$W/bad3"
mkdir -p "$W/bad4"; cp "$W/j1/trials.json" "$W/bad4/"
{ head -n 1 "$W/j1/results.jsonl"; echo "{not json"; sed -n 2p "$W/j1/results.jsonl"; } >"$W/bad4/results.jsonl"
expect_bad "a corrupt line names the file and line" "results.jsonl:2" trials "$S" -n $N --seed 3 --resume --out "$W/bad4"
mkdir -p "$W/bad6"; cp "$W/j1/results.jsonl" "$W/bad6/"
expect_bad "results without trials.json are not resumed" "trials.json" trials "$S" -n $N --seed 3 --resume --out "$W/bad6"
expect_bad "a missing scenario" "nope.yaml" trials "$W/nope.yaml" -n 2 --out "$W/bad5"

finish

#pragma once
// `mpirun -np K boomerang trials ...`: rank r runs the trials i with i % K == r (into
// DIR/rank-r, its own resumable part), then rank 0 gathers every part's lines over MPI and
// writes DIR/results.jsonl, summary.json and report.png: the same results as a local run.
// The ranks share no file system, only MPI. Built only where OpenMPI was found at
// configure time (BOOMERANG_WITH_MPI); elsewhere an mpirun start is refused, rather than
// K copies of the whole run writing over each other.
#include "tools/trials/trials_run.h"

namespace boomerang::tools {

struct MpiWorld {
  // True when this process was started by mpirun (or an MPI process manager).
  static bool Active();
};

// Runs `options` as this process's rank. Returns the exit code.
int RunTrialsMpi(trials::TrialsRunOptions options);

}  // namespace boomerang::tools

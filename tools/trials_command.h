#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace boomerang::tools {

struct TrialsOptions {
  std::string scenario;
  int n = 0;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string out_dir;
  bool resume = false;
  std::string shard;  // "I/K", 1-based; empty: the whole run
  std::vector<std::string> overrides;
  bool quiet = false;  // no progress
};

// `boomerang trials`: a Monte Carlo run (locally, as one shard, or as the ranks of an MPI
// job when started under mpirun in an MPI build). Returns the exit code.
int RunTrialsCommand(const TrialsOptions& options, const std::string& program);

// `boomerang trials-merge DIR... --out OUT`.
int RunTrialsMerge(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace boomerang::tools

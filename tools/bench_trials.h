#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace boomerang::tools {

struct BenchTrialsOptions {
  std::string scenario = "data/scenarios/trials_autzen.yaml";
  int trials = 6;  // per measurement; even, so 2 jobs can share them
  std::uint64_t seed = 1;
};

// `boomerang bench trials`: trials per hour with 1 job and with 2 jobs (threads of one
// process), run back to back on the same trials, each measurement a fresh `boomerang
// trials` process with llvmpipe rasterising on each job's own thread (LP_NUM_THREADS=0), and the
// scaling efficiency (2-job rate / (2 x 1-job rate)); then the same trials as two
// single-job processes (--shard 1/2 and 2/2 side by side), which shows what the threads
// lose to sharing one process. Also checks that all three gave the same results.
nlohmann::ordered_json RunBenchTrials(const BenchTrialsOptions& options);

}  // namespace boomerang::tools

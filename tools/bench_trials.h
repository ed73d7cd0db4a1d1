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

// `boomerang bench trials`: trials per hour with 1 job and with 2 jobs, run back to back
// on the same trials (llvmpipe limited to one thread per job in both), and the scaling
// efficiency (2-job rate / (2 x 1-job rate)). Also checks that both gave the same results.
nlohmann::ordered_json RunBenchTrials(const BenchTrialsOptions& options);

}  // namespace boomerang::tools

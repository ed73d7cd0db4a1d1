#pragma once
// Trial i of a Monte Carlo run: its seed, derived from (run seed, i) only, and its sampled
// variables, each drawn from its own named stream of that seed, turned into the --set
// overrides that make the trial's scenario. The same (run seed, i) gives the same trial
// whether it runs alone, in a thread, in a shard or in an MPI rank, and
// `boomerang fly SCENARIO --seed <seed> --set <overrides>...` replays it.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rig/scenario.h"
#include "tools/trials/trials_params.h"

namespace boomerang::tools::trials {

struct SampledTrial {
  int index = 0;
  std::uint64_t seed = 0;
  nlohmann::ordered_json values;       // variable name -> sampled value (number or string)
  std::vector<std::string> overrides;  // dotted.key=value, in a fixed order
};

// The seed of trial `index` in a run seeded `run_seed`.
std::uint64_t TrialSeed(std::uint64_t run_seed, int index);

class TrialSampler {
 public:
  // `base` is the scenario with the run's own overrides but none of the trial's: its home
  // and route are what the route variables transform.
  TrialSampler(TrialsParams params, rig::Scenario base);

  SampledTrial Sample(std::uint64_t run_seed, int index) const;

  const TrialsParams& params() const { return params_; }

 private:
  nlohmann::ordered_json Draw(std::uint64_t trial_seed) const;
  std::vector<std::string> Overrides(const nlohmann::ordered_json& values) const;

  TrialsParams params_;
  rig::Scenario base_;
};

// A number as the shortest text that reads back to the same double ("%.17g" trimmed).
std::string ExactNumber(double v);

}  // namespace boomerang::tools::trials

#pragma once
// Runs one sampled trial and turns it into its line of results.jsonl: the trial's seed,
// its sampled variables, the summary metrics of `boomerang fly`, the state hash, where it
// ended, its true track (1 Hz) and the exact command that replays it. A trial that throws
// is recorded (outcome `error`) instead of stopping the run; one that diverges (NaN) is
// `aborted` by the trial loop itself; one past the wall-time limit is `wall_timeout`.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/trials/trial_sampler.h"

namespace boomerang::tools::trials {

// What names a Monte Carlo run: every trial of it follows from these.
struct TrialsRunId {
  std::string scenario_path;
  std::vector<std::string> overrides;  // the run's own --set, before each trial's
  std::uint64_t seed = 1;
};

struct TrialRecordOptions {
  double wall_timeout_s = 0.0;        // 0: none
  std::string program = "boomerang";  // how the replay command names the executable
};

nlohmann::ordered_json RunTrialRecord(const TrialsRunId& run, const SampledTrial& trial,
                                      const TrialRecordOptions& options);

// `boomerang fly ...` that replays the trial bit for bit (shell-quoted).
std::string ReplayCommand(const TrialsRunId& run, const SampledTrial& trial, const std::string& program);

// Quotes a word for a POSIX shell.
std::string ShellQuote(const std::string& word);

}  // namespace boomerang::tools::trials

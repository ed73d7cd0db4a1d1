#pragma once
// A Monte Carlo run: N seeded trials of one scenario, J at a time in threads (each trial
// has its own renderer context), appended to DIR/results.jsonl as they end, resumable, and
// split into parts (job-array shards or MPI ranks) whose merged results equal a local run.
//
// DIR holds: trials.json (what the run is: checked on --resume and by trials-merge),
// results.jsonl (one line per trial, sorted by trial once the run ends), summary.json,
// report.png, and run.json (wall time, trials per hour, peak RSS: the only figures that
// depend on the machine).
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/trials/trial_record.h"

namespace boomerang::tools::trials {

struct TrialsRunOptions {
  TrialsRunId run;     // scenario, its --set overrides, the run seed
  int trials = 0;      // N, all parts together, >= 1
  int jobs = 1;        // trials at a time in this process, >= 1
  int part_index = 0;  // this part runs trials i with i % part_count == part_index
  int part_count = 1;
  std::string out_dir;
  bool resume = false;                // keep the finished trials in out_dir, run the rest
  std::string program = "boomerang";  // for the replay commands
  bool progress = true;               // on stderr
  std::string progress_label = "trials";
};

struct TrialsRunStats {
  int to_run = 0;    // trials this call ran
  int kept = 0;      // finished trials found in out_dir (resume)
  int failures = 0;  // of those it ran
  double wall_s = 0.0;
  long peak_rss_kib = 0;
};

// Runs this part's missing trials into options.out_dir/results.jsonl. Returns the part's
// lines (sorted by trial) through `lines` when given. Bad input (the scenario, its trials
// section, a results folder of another run) is a ConfigError.
TrialsRunStats RunTrialsPart(const TrialsRunOptions& options, std::vector<nlohmann::ordered_json>* lines = nullptr);

// What trials.json says of a run.
nlohmann::ordered_json TrialsManifest(const TrialsRunOptions& options);

// Writes results.jsonl (sorted), summary.json and report.png of `lines` into `dir`, for a
// run described by `manifest`; `stats` (may be null) goes to run.json.
void WriteTrialsOutputs(const std::string& dir, const nlohmann::ordered_json& manifest,
                        std::vector<nlohmann::ordered_json> lines, const TrialsRunStats* stats);

// `boomerang trials-merge DIR... --out OUT`: the union of the parts' results (each folder's
// trials.json must describe the same run; a trial found twice must be identical).
// Returns the number of trials missing from the union.
int MergeTrials(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace boomerang::tools::trials

#pragma once
// Progress of a Monte Carlo run on stderr: a bar with trials done, failures so far and an
// ETA when stderr is a terminal; plain lines (every 10 % or 30 s) when it is not, so logs
// of batch jobs stay readable. Wall time is used only here, never in results.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace boomerang::tools::trials {

class TrialsProgress {
 public:
  // `total` trials to run in this process, `label` e.g. "trials" or "rank 1/4".
  TrialsProgress(int total, std::string label, bool enabled = true);
  void TrialDone(bool failed);  // thread-safe
  void Finish();

 private:
  void Print(bool final);
  int total_, done_ = 0, failed_ = 0;
  std::string label_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  int last_decile_ = 0;
  std::mutex mutex_;
};

}  // namespace boomerang::tools::trials

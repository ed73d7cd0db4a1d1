#pragma once
// Per-pair measurements folded into table rows: one per detector and (world, family),
// then per detector and world over all families ("all"), then per detector over
// everything (world "all", family "all": the row the paper's Table 4 layout shows).
//
// How each column is folded over the pairs of a group:
//   keypoints        mean count over the group's distinct images (reference included)
//   tracked_pct      mean over pairs of found / eligible (tracking.h); chance_pct likewise
//   drift_px         mean over pairs (with at least one found) of their mean drift
//   time_ms, cpu_ms  median over every timed detect() call on the group's images (wall
//                    clock, and the CPU time of the detecting thread)
//   repeatability    mean over pairs (overlap.h); matching_score likewise (matching.h)
//   h_acc_*          percent of the group's pairs whose corner error is <= 1, 3, 5 px
#include <string>
#include <vector>

#include "tools/detector_bench/bench_runner.h"
#include "tools/detector_bench/pair_set.h"

namespace boomerang::tools::detector_bench {

struct TableRow {
  std::string detector;
  std::string world;   // a world's name, or "all"
  std::string family;  // a family's name, or "all"
  bool available = true;
  std::string note;        // "unavailable in this OpenCV build" for a missing detector
  std::string descriptor;  // "own" or "ORB (borrowed)"
  int pairs = 0;
  int images = 0;
  double keypoints = 0.0;
  double tracked_pct = 0.0;
  double chance_pct = 0.0;  // what chance alone would find at the detector's density
  double drift_px = 0.0;    // NaN when nothing was found in any pair
  double time_ms = 0.0;
  double cpu_ms = 0.0;
  double repeatability_pct = 0.0;
  double matching_score_pct = 0.0;
  double h_acc_1px_pct = 0.0;
  double h_acc_3px_pct = 0.0;
  double h_acc_5px_pct = 0.0;
};

// Rows in detector order; for each detector its (world, family) groups in the order the
// pairs first show them, then each world's "all", then ("all", "all").
std::vector<TableRow> Aggregate(const PairSet& set, const std::vector<DetectorResults>& results);

// The row of `detector` for (world, family), or null.
const TableRow* FindRow(const std::vector<TableRow>& rows, const std::string& detector, const std::string& world,
                        const std::string& family);

// Indices (ascending) of the best `n` of `values` (larger is better when
// `higher_better`), and of any value tied with the n-th best; NaNs never count.
std::vector<int> BestIndices(const std::vector<double>& values, bool higher_better, int n = 4);

}  // namespace boomerang::tools::detector_bench

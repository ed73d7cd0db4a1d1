#pragma once
// The benchmark's files: table.csv (one row per detector and family, see table_rows.h),
// pairs.csv (every pair and detector), table.md (the paper's Table 4 layout with the
// paper's figures beside ours, then the standard protocol by family and by world) and
// summary.json. Numbers are printed with fixed decimals, so two runs give the same bytes
// except for the times (the last columns of the CSVs, and the time fields of the JSON).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/detector_bench/bench_runner.h"
#include "tools/detector_bench/pair_set.h"
#include "tools/detector_bench/table_rows.h"

namespace boomerang::tools::detector_bench {

struct ReportInfo {
  std::string command;              // the command line that made it
  std::vector<std::string> worlds;  // "name: description"
  cv::Size frame_size;
  BenchParams params;
  double run_seconds = 0.0;  // wall time of the whole run
  std::string machine;       // e.g. "2 CPU cores; OpenCV 4.6.0 on 1 thread"
};

// Each throws std::runtime_error when the file cannot be written.
void WriteTableCsv(const std::string& path, const std::vector<TableRow>& rows);
void WritePairsCsv(const std::string& path, const PairSet& set, const std::vector<DetectorResults>& results);
void WriteTableMarkdown(const std::string& path, const std::vector<TableRow>& rows, const ReportInfo& info);
nlohmann::json SummaryJson(const PairSet& set, const std::vector<DetectorResults>& results,
                           const std::vector<TableRow>& rows, const ReportInfo& info);

// "12.3" with `decimals` decimals; "" for NaN, "inf" for infinity.
std::string Fixed(double v, int decimals);

}  // namespace boomerang::tools::detector_bench

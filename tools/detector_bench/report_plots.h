#pragma once
// The benchmark's PNG plots, drawn with OpenCV through rig::PlotAxes: a metric against a
// family's level (one line per detector; at each level the mean over the worlds), and
// detection time against keypoint count (one marker per detector, all pairs).
#include <string>
#include <vector>

#include "tools/detector_bench/bench_runner.h"
#include "tools/detector_bench/pair_set.h"
#include "tools/detector_bench/table_rows.h"

namespace boomerang::tools::detector_bench {

enum class PlotMetric { kRepeatability, kTracked };

// False (and nothing written) when the set has no pair of `family`. Throws
// std::runtime_error when the file cannot be written.
bool PlotAgainstLevel(const std::string& path, const PairSet& set, const std::vector<DetectorResults>& results,
                      const std::string& family, PlotMetric metric, const std::string& x_label);

// Median detection CPU time (ms) against mean keypoint count, log10 axes.
void PlotTimeVsKeypoints(const std::string& path, const std::vector<TableRow>& rows);

}  // namespace boomerang::tools::detector_bench

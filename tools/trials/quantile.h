#pragma once
// The p-quantile of ascending values, interpolating linearly between order statistics
// (Hyndman & Fan type 7, NumPy's default): the rule behind every CEP50 and R95 the trials
// print or draw, so summary.json and report.png agree.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace boomerang::tools::trials {

// p in [0, 1] (clamped). Empty: NaN.
inline double Quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace boomerang::tools::trials

#include "tools/detector_bench/tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "tools/detector_bench/homography.h"
#include "tools/detector_bench/point_grid.h"

namespace boomerang::tools::detector_bench {

double TrackingResult::MeanDriftPx() const {
  return found > 0 ? drift_sum_px / found : std::numeric_limits<double>::quiet_NaN();
}

bool RegionInside(const cv::Matx33d& H, const cv::Point2d& p, double radius_px, cv::Size size, cv::Point2d& mapped) {
  if (!Apply(H, p, mapped)) return false;
  // The region's radius after the map: the local scale sqrt|det J|.
  const double r = radius_px * std::sqrt(std::abs(cv::determinant(Jacobian(H, p))));
  return mapped.x - r >= -0.5 && mapped.y - r >= -0.5 && mapped.x + r <= size.width - 0.5 &&
         mapped.y + r <= size.height - 0.5;
}

TrackingResult TrackFeatures(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                             const cv::Matx33d& H_ab, cv::Size size_b, const TrackingParams& params) {
  ValidateParams("tracking", params);
  TrackingResult result;
  const double density = static_cast<double>(b.size()) / std::max(1, size_b.area());
  const double disc = 3.14159265358979323846 * params.epsilon_px * params.epsilon_px;
  result.chance_pct = 100.0 * (1.0 - std::exp(-density * disc));
  std::vector<cv::Point2d> pb;
  pb.reserve(b.size());
  for (const cv::KeyPoint& k : b) pb.emplace_back(k.pt.x, k.pt.y);
  const PointGrid grid(pb, std::max(params.epsilon_px, 1.0));
  // Every (a, b) pair within epsilon, then the closest first, each point used once.
  std::vector<std::tuple<double, int, int>> candidates;
  std::vector<int> near;
  for (int i = 0; i < static_cast<int>(a.size()); ++i) {
    const cv::KeyPoint& k = a[static_cast<std::size_t>(i)];
    cv::Point2d q;
    if (!RegionInside(H_ab, cv::Point2d(k.pt.x, k.pt.y), 0.5 * k.size, size_b, q)) continue;
    ++result.eligible;
    grid.Near(q, params.epsilon_px, near);
    for (const int j : near) {
      const double dx = pb[static_cast<std::size_t>(j)].x - q.x, dy = pb[static_cast<std::size_t>(j)].y - q.y;
      candidates.emplace_back(std::sqrt(dx * dx + dy * dy), i, j);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> used_a(a.size(), 0), used_b(b.size(), 0);
  for (const auto& [d, i, j] : candidates) {
    if (used_a[static_cast<std::size_t>(i)] || used_b[static_cast<std::size_t>(j)]) continue;
    used_a[static_cast<std::size_t>(i)] = used_b[static_cast<std::size_t>(j)] = 1;
    ++result.found;
    result.drift_sum_px += d;
    result.matches.emplace_back(i, j);
  }
  std::sort(result.matches.begin(), result.matches.end());
  return result;
}

}  // namespace boomerang::tools::detector_bench

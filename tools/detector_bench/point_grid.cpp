#include "tools/detector_bench/point_grid.h"

#include <algorithm>
#include <cmath>

namespace boomerang::tools::detector_bench {

PointGrid::PointGrid(const std::vector<cv::Point2d>& points, double cell_px) : points_(points), cell_(cell_px) {
  if (points_.empty()) return;
  double x1 = points_[0].x, y1 = points_[0].y;
  x0_ = x1;
  y0_ = y1;
  for (const cv::Point2d& p : points_) {
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  cols_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  rows_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  buckets_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), {});
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    const int c = static_cast<int>((points_[static_cast<std::size_t>(i)].x - x0_) / cell_);
    const int r = static_cast<int>((points_[static_cast<std::size_t>(i)].y - y0_) / cell_);
    buckets_[static_cast<std::size_t>(r) * cols_ + c].push_back(i);
  }
}

void PointGrid::Near(const cv::Point2d& q, double radius, std::vector<int>& out) const {
  out.clear();
  if (points_.empty()) return;
  const int c0 = std::max(0, static_cast<int>(std::floor((q.x - radius - x0_) / cell_)));
  const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((q.x + radius - x0_) / cell_)));
  const int r0 = std::max(0, static_cast<int>(std::floor((q.y - radius - y0_) / cell_)));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((q.y + radius - y0_) / cell_)));
  const double r2 = radius * radius;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      for (const int i : buckets_[static_cast<std::size_t>(r) * cols_ + c]) {
        const cv::Point2d& p = points_[static_cast<std::size_t>(i)];
        const double dx = p.x - q.x, dy = p.y - q.y;
        if (dx * dx + dy * dy <= r2) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace boomerang::tools::detector_bench

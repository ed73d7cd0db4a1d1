#pragma once
// Points bucketed in a uniform grid, for "which points lie within r of q" without
// comparing every pair (FAST gives thousands of points per frame). Results come in
// index order, so what is built on them never depends on the bucketing.
#include <opencv2/core.hpp>
#include <vector>

namespace boomerang::tools::detector_bench {

class PointGrid {
 public:
  // `cell_px` > 0: the bucket side.
  PointGrid(const std::vector<cv::Point2d>& points, double cell_px);
  // Indices of the points within `radius` of q (distance <= radius), ascending.
  void Near(const cv::Point2d& q, double radius, std::vector<int>& out) const;

 private:
  std::vector<cv::Point2d> points_;
  double cell_ = 1.0;
  double x0_ = 0.0, y0_ = 0.0;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace boomerang::tools::detector_bench

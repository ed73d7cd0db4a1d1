#include "nav/localization/ground_alignment.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace boomerang::nav {

Eigen::Vector2d GroundAlignment::Apply(const Eigen::Vector2d& p) const {
  const double c = scale * std::cos(angle_rad), s = scale * std::sin(angle_rad);
  const Eigen::Vector2d d = p - center;
  return center + translation + Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
}

GroundAlignment AlignGround(const std::vector<FeatureMatch>& matches, const Eigen::Vector2d& pivot,
                            const AlignmentParams& params) {
  GroundAlignment a;
  a.center = pivot;
  a.matches = static_cast<int>(matches.size());
  if (a.matches < 3) {
    a.reason = "too few matches (" + std::to_string(a.matches) + ")";
    return a;
  }
  std::vector<cv::Point2f> from, to;
  from.reserve(matches.size());
  to.reserve(matches.size());
  for (const FeatureMatch& m : matches) {
    from.emplace_back(static_cast<float>(m.from.x() - pivot.x()), static_cast<float>(m.from.y() - pivot.y()));
    to.emplace_back(static_cast<float>(m.to.x() - pivot.x()), static_cast<float>(m.to.y() - pivot.y()));
  }
  // OpenCV's RANSAC draws from its own fixed-seed generator: the same matches give the
  // same transform on every run and thread.
  std::vector<std::uint8_t> inlier_mask;
  const cv::Mat T = cv::estimateAffinePartial2D(
      from, to, inlier_mask, cv::RANSAC, params.ransac_threshold_m, static_cast<std::size_t>(params.ransac_iterations),
      params.ransac_confidence, static_cast<std::size_t>(params.refine_iterations));
  if (T.empty()) {
    a.reason = "no consistent transform";
    return a;
  }
  a.found = true;
  const double c = T.at<double>(0, 0), s = T.at<double>(1, 0);
  a.scale = std::hypot(c, s);
  a.angle_rad = std::atan2(s, c);
  a.translation = Eigen::Vector2d(T.at<double>(0, 2), T.at<double>(1, 2));

  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double sq = 0.0;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (!inlier_mask[i]) continue;
    ++a.inliers;
    centroid += matches[i].to;
    sq += (a.Apply(matches[i].from) - matches[i].to).squaredNorm();
  }
  if (a.inliers > 0) {
    centroid /= a.inliers;
    a.rms_m = std::sqrt(sq / a.inliers);
    double spread = 0.0;
    for (std::size_t i = 0; i < matches.size(); ++i) {
      if (inlier_mask[i]) spread += (matches[i].to - centroid).squaredNorm();
    }
    a.spread_m = std::sqrt(spread / a.inliers);
  }

  const double ratio = static_cast<double>(a.inliers) / a.matches;
  a.supported = a.inliers >= params.min_inliers && ratio >= params.min_inlier_ratio;
  if (a.inliers < params.min_inliers) {
    a.reason = "too few inliers (" + std::to_string(a.inliers) + ")";
  } else if (ratio < params.min_inlier_ratio) {
    a.reason = "inlier ratio too low";
  } else if (std::abs(a.scale - 1.0) > params.max_scale_error) {
    a.reason = "scale off";
  } else if (std::abs(a.angle_rad) > params.max_rotation_rad) {
    a.reason = "rotation too large";
  } else {
    a.accepted = true;
  }
  return a;
}

}  // namespace boomerang::nav

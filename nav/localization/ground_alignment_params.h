#pragma once
// RANSAC alignment of matched ground points and its quality test
// (nav/localization/ground_alignment.h).

namespace boomerang::nav {

struct AlignmentParams {
  double ransac_threshold_m = 1.0;  // inlier distance on the ground, m, (0, 100]
  int ransac_iterations = 500;      // [1, 100000]
  double ransac_confidence = 0.995; // (0, 1)
  int refine_iterations = 10;       // Levenberg-Marquardt on the inliers, [0, 1000]
  // Quality test.
  int min_inliers = 12;             // [3, 100000]
  double min_inlier_ratio = 0.3;    // inliers / matches, [0, 1]
  double max_scale_error = 0.08;    // |scale - 1|, [0, 1]
  double max_rotation_rad = 0.15;   // |rotation|, [0, pi]
};

}  // namespace boomerang::nav

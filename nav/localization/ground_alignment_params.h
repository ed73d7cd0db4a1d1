#pragma once
// RANSAC alignment of matched ground points and its quality test
// (nav/localization/ground_alignment.h).

#include "rig/base/params.h"

namespace boomerang::nav {

struct AlignmentParams {
  double ransac_threshold_m = 1.0;  // inlier distance on the ground, m
  int ransac_iterations = 500;
  double ransac_confidence = 0.995;
  int refine_iterations = 10;  // Levenberg-Marquardt on the inliers
  // Quality test.
  int min_inliers = 12;
  double min_inlier_ratio = 0.3;   // inliers / matches
  double max_scale_error = 0.08;   // |scale - 1|
  double max_rotation_rad = 0.15;  // |rotation|

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("ransac_threshold_m", ransac_threshold_m, "m", Range::Above(0, 100));
    a->Visit("ransac_iterations", ransac_iterations, "", Range::Between(1, 100000));
    a->Visit("ransac_confidence", ransac_confidence, "", Range{0.0, 1.0, true, true});
    a->Visit("refine_iterations", refine_iterations, "", Range::Between(0, 1000));
    a->Visit("min_inliers", min_inliers, "", Range::Between(3, 100000));
    a->Visit("min_inlier_ratio", min_inlier_ratio, "", Range::Between(0, 1));
    a->Visit("max_scale_error", max_scale_error, "", Range::Between(0, 1));
    a->Visit("max_rotation_rad", max_rotation_rad, "rad", Range::Between(0, 3.141592653589793));
  }
};

}  // namespace boomerang::nav

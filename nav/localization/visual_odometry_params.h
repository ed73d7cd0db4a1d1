#pragma once
// Keyframe odometry: matching, alignment and the displacement's uncertainty
// (nav/localization/visual_odometry.h).
#include "nav/localization/feature_matcher_params.h"
#include "nav/localization/ground_alignment_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct VisualOdometryParams {
  MatchParams match{.gate_radius_m = 6.0, .max_hamming = 64, .ratio = 0.8};
  AlignmentParams alignment{.ransac_threshold_m = 0.6, .min_inliers = 20};
  // A new keyframe after this long, s; longer gives a finer velocity.
  double keyframe_interval_s = 0.5;
  // Floor of the displacement's 1-sigma, m; plus this fraction of the displacement
  // (height error scales it).
  double min_displacement_sigma_m = 0.05;
  double displacement_sigma_fraction = 0.01;
  double sigma_inflation = 3.0;  // as MapLocalizerParams

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("match", match);
    a->Section("alignment", alignment);
    a->Visit("keyframe_interval_s", keyframe_interval_s, "s", Range::Above(0, 5));
    a->Visit("min_displacement_sigma_m", min_displacement_sigma_m, "m", Range::Positive());
    a->Visit("displacement_sigma_fraction", displacement_sigma_fraction, "", Range::Between(0, 1));
    a->Visit("sigma_inflation", sigma_inflation, "", Range::AtLeast(1));
  }
};

}  // namespace boomerang::nav

#pragma once
// Frame-to-keyframe visual odometry on the ground plane. Both frames are projected with
// the pose estimate of their own time, so the similarity between them is the error the
// estimate made in between; corrected, the displacement over the interval is a measured
// mean velocity. It bridges stretches where the map gives no fix, and grows the map
// when there never was GPS.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "nav/localization/feature_matcher.h"
#include "nav/localization/ground_alignment.h"
#include "nav/localization/visual_odometry_params.h"
#include "nav/vision/ground_feature.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

struct VelocityFix {
  bool accepted = false;
  std::string reason;
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();      // mean velocity over the interval, m/s
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();  // (m/s)^2
  msgs::TimeNs t_mid = 0;                             // middle of the interval
  GroundAlignment alignment;
};

class VisualOdometry {
 public:
  explicit VisualOdometry(const VisualOdometryParams& params = {});

  bool has_keyframe() const { return has_keyframe_; }
  // True once a keyframe is old enough to measure against.
  bool Due(msgs::TimeNs t) const;
  // `frame` projected with the estimate at t, whose body position was p_est.
  VelocityFix Track(const std::vector<GroundFeature>& frame, const Eigen::Vector2d& p_est, msgs::TimeNs t);
  // The reference for the next Track; call after the filter has used the fix, with the
  // frame reprojected on the updated estimate.
  void SetKeyframe(const std::vector<GroundFeature>& frame, const Eigen::Vector2d& p_est, msgs::TimeNs t);
  void Reset() { has_keyframe_ = false; }

  const VisualOdometryParams& params() const { return params_; }

 private:
  VisualOdometryParams params_;
  bool has_keyframe_ = false;
  std::vector<GroundFeature> keyframe_;
  Eigen::Vector2d keyframe_p_ = Eigen::Vector2d::Zero();
  msgs::TimeNs keyframe_t_ = 0;
  std::vector<FeatureMatch> matches_;
};

}  // namespace boomerang::nav

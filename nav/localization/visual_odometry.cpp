#include "nav/localization/visual_odometry.h"

#include <cmath>
#include <stdexcept>

#include "nav/localization/map_localizer.h"

namespace boomerang::nav {

VisualOdometry::VisualOdometry(const VisualOdometryParams& params) : params_(params) {
  ValidateParams("odometry", params_);
  keyframe_.reserve(1024);
  matches_.reserve(1024);
}

bool VisualOdometry::Due(msgs::TimeNs t) const {
  return has_keyframe_ && t - keyframe_t_ >= msgs::FromSeconds(params_.keyframe_interval_s);
}

VelocityFix VisualOdometry::Track(const std::vector<GroundFeature>& frame, const Eigen::Vector2d& p_est,
                                  msgs::TimeNs t) {
  VelocityFix fix;
  if (!has_keyframe_) {
    fix.reason = "no keyframe";
    return fix;
  }
  MatchToFeatures(frame, keyframe_, params_.match, matches_);
  fix.alignment = AlignGround(matches_, p_est, params_.alignment);
  if (!fix.alignment.accepted) {
    fix.reason = fix.alignment.reason;
    return fix;
  }
  const double dt = msgs::ToSeconds(t - keyframe_t_);
  if (!(dt > 0.0)) {
    fix.reason = "no time since the keyframe";
    return fix;
  }
  // Where the current body is, in the keyframe's (estimate-projected) ground frame.
  const Eigen::Vector2d displacement = fix.alignment.Apply(p_est) - keyframe_p_;
  const double sigma_d =
      std::hypot(TranslationSigma(fix.alignment, params_.sigma_inflation, params_.min_displacement_sigma_m),
                 params_.displacement_sigma_fraction * displacement.norm());
  fix.accepted = true;
  fix.v_W = displacement / dt;
  fix.cov = (sigma_d * sigma_d / (dt * dt)) * Eigen::Matrix2d::Identity();
  fix.t_mid = keyframe_t_ + (t - keyframe_t_) / 2;
  return fix;
}

void VisualOdometry::SetKeyframe(const std::vector<GroundFeature>& frame, const Eigen::Vector2d& p_est,
                                 msgs::TimeNs t) {
  keyframe_.assign(frame.begin(), frame.end());
  keyframe_p_ = p_est;
  keyframe_t_ = t;
  has_keyframe_ = !frame.empty();
}

}  // namespace boomerang::nav

#include "nav/mission/headway_guard.h"

#include <algorithm>
#include <cstdio>

namespace boomerang::nav {

namespace {
constexpr double kRadToDeg = 57.29577951308232;
constexpr msgs::TimeNs kSamplePeriodNs = 1'000'000'000;  // one window sample a second
// Faster than this when its target changes, the vehicle gets a window of grace.
constexpr double kMovingMps = 2.0;
}  // namespace

HeadwayGuard::HeadwayGuard(const HeadwayGuardParams& params, double base_tilt_rad)
    : params_((ValidateParams("mission.headway", params), params)) {
  advice_.max_tilt_rad = base_tilt_rad;
  window_.reserve(static_cast<std::size_t>(params_.window_s) + 2);
}

void HeadwayGuard::Restart() { window_.clear(); }

const HeadwayAdvice& HeadwayGuard::Update(const msgs::NavEstimate& est, const Eigen::Vector2d& target_W, bool judged,
                                          msgs::TimeNs t) {
  advice_.action = HeadwayAction::kNone;
  if (!params_.enabled || landing_) return advice_;
  if (!judged || !est.position_valid || target_W != target_W_) {
    target_W_ = target_W;
    Restart();
    // A new target while moving: the vehicle may be turning around from full speed the
    // other way (the return's first seconds), which is not a loss of headway; judged
    // from a window later. From rest (the take-off) at once: a wind that blows it off
    // its take-off point must be met before it has gone far.
    const bool moving = est.v_WB.head<2>().norm() > kMovingMps;
    grace_until_ = moving ? t + msgs::FromSeconds(params_.window_s) : t;
    return advice_;
  }
  if (t < grace_until_) return advice_;
  const double distance = (target_W - est.p_WB.head<2>()).norm();
  if (!window_.empty() && t - window_.back().t < kSamplePeriodNs) return advice_;
  window_.push_back({t, distance});
  const msgs::TimeNs span = t - window_.front().t;
  if (msgs::ToSeconds(span) + 1e-9 < params_.window_s) return advice_;
  const double progress = (window_.front().distance_m - distance) / msgs::ToSeconds(span);
  window_.erase(window_.begin());
  if (distance < params_.min_distance_m || progress >= params_.min_progress_mps) return advice_;

  // Headway lost: one step up the ladder, then a fresh window to judge it by.
  Restart();
  const bool above_floor = est.p_WB.z() > params_.floor_height_m + 1.0;
  if (descending_ && above_floor) return advice_;  // still on the way down: judged again at the floor
  char text[200];
  const double tilt_deg = advice_.max_tilt_rad * kRadToDeg;
  if (advice_.max_tilt_rad < params_.max_tilt_rad - 1e-9) {
    advice_.max_tilt_rad = std::min(params_.max_tilt_rad, advice_.max_tilt_rad + params_.tilt_step_rad);
    advice_.action = HeadwayAction::kRaiseTilt;
    std::snprintf(text, sizeof text, "wind: %.2f m/s toward the target %.0f m away; tilt allowance %.1f -> %.1f deg",
                  progress, distance, tilt_deg, advice_.max_tilt_rad * kRadToDeg);
  } else if (!descending_ && above_floor) {
    descending_ = true;
    advice_.action = HeadwayAction::kDescend;
    std::snprintf(text, sizeof text,
                  "wind: %.2f m/s toward the target %.0f m away at %.1f deg; descending to %.0f m, where it is weaker",
                  progress, distance, tilt_deg, params_.floor_height_m);
  } else {
    landing_ = true;
    advice_.action = HeadwayAction::kLand;
    std::snprintf(text, sizeof text,
                  "wind: %.2f m/s toward the target %.0f m away at %.1f deg and %.0f m; landing short", progress,
                  distance, tilt_deg, est.p_WB.z());
  }
  advice_.reason = text;
  return advice_;
}

}  // namespace boomerang::nav

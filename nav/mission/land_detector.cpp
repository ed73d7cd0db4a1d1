#include "nav/mission/land_detector.h"

#include <algorithm>
#include <cmath>

namespace boomerang::nav {

LandDetector::LandDetector(const LandDetectorParams& params)
    : params_((ValidateParams("land_detector", params), params)) {}

void LandDetector::Reset() {
  out_ = {};
  ground_contact_since_ = -1;
  touchdown_since_ = -1;
}

const LandDetection& LandDetector::Update(const msgs::NavEstimate& est, double height_setpoint_m, double target_z,
                                          bool low_thrust, msgs::TimeNs t) {
  const bool slow = std::abs(est.v_WB.z()) < params_.touchdown_speed_mps;
  const bool low = est.p_WB.z() < params_.touchdown_height_m && height_setpoint_m <= 0.0;
  const bool ramp_done = height_setpoint_m <= target_z;
  const bool held_up = ramp_done && height_setpoint_m < est.p_WB.z() - params_.touchdown_setpoint_gap_m;
  out_.ground_contact = slow && (low || held_up);
  if (out_.ground_contact) {
    if (ground_contact_since_ < 0) ground_contact_since_ = t;
    const double ramp = msgs::ToSeconds(t - ground_contact_since_) / params_.touchdown_thrust_ramp_s;
    out_.max_thrust_ratio = std::max(0.0, 1.0 - ramp);
  } else {
    ground_contact_since_ = -1;
    out_.max_thrust_ratio = std::numeric_limits<double>::infinity();
  }
  out_.maybe_landed = out_.ground_contact && low_thrust;
  out_.landed = false;
  if (out_.maybe_landed) {
    if (touchdown_since_ < 0) touchdown_since_ = t;
    out_.landed = msgs::ToSeconds(t - touchdown_since_) >= params_.touchdown_confirm_s;
  } else {
    touchdown_since_ = -1;
  }
  return out_;
}

}  // namespace boomerang::nav

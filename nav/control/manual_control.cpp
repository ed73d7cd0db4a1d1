#include "nav/control/manual_control.h"

#include <algorithm>

#include "nav/control/attitude.h"

namespace boomerang::nav {

ManualControl::ManualControl(const ManualControlParams& params)
    : params_((ValidateParams("control.manual", params), params)) {
  throttle_.deadband = params_.throttle_deadband;
  throttle_.expo = 0.0;  // a climb rate proportional to the stick
}

void ManualControl::Reset(const msgs::NavEstimate& est) {
  yaw_sp_ = YawZyx(est.q_WB);
  height_sp_ = est.p_WB.z();
}

msgs::AttitudeHeightCommand ManualControl::Update(const msgs::RcFrame& rc, const msgs::NavEstimate& est, msgs::TimeNs t,
                                                  double dt_s) {
  const ManualControlParams& p = params_;
  msgs::AttitudeHeightCommand cmd;
  cmd.t_sample = t;
  cmd.roll = ShapeStick(rc.roll, p.sticks) * p.max_tilt_rad;
  cmd.pitch = ShapeStick(rc.pitch, p.sticks) * p.max_tilt_rad;
  yaw_sp_ = WrapAngle(yaw_sp_ - ShapeStick(rc.yaw, p.sticks) * p.max_yaw_rate_radps * dt_s);
  cmd.yaw = yaw_sp_;

  if (rc.mode == msgs::ManualMode::kStabilized) {
    const double v = std::clamp(rc.throttle, -1.0, 1.0);
    cmd.collective_ratio = v >= 0.0 ? 1.0 + v * (p.max_thrust_ratio - 1.0) : 1.0 + v * (1.0 - p.min_thrust_ratio);
    height_sp_ = est.p_WB.z();  // altitude mode, when it comes, holds from here
  } else {
    const double v = ShapeStick(rc.throttle, throttle_);
    const double rate = v >= 0.0 ? v * p.max_climb_mps : v * p.max_descent_mps;
    height_sp_ += rate * dt_s;
    const double z = est.p_WB.z();
    height_sp_ = std::clamp(height_sp_, z - p.max_height_lead_m, z + p.max_height_lead_m);
  }
  cmd.height_m = height_sp_;
  return cmd;
}

}  // namespace boomerang::nav

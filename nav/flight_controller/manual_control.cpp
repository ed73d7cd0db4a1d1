#include "nav/flight_controller/manual_control.h"

#include <algorithm>
#include <cmath>

namespace boomerang::nav {

namespace {
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

double YawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

double WrapPi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }
}  // namespace

ManualControl::ManualControl(const ManualControlParams& params)
    : params_((ValidateParams("flight_controller.manual", params), params)) {}

void ManualControl::Reset(const msgs::NavEstimate& est) {
  yaw_sp_ = YawOf(est.q_WB);
  height_sp_ = est.p_WB.z();
}

msgs::AttitudeHeightCommand ManualControl::Update(const msgs::RcFrame& rc, const msgs::NavEstimate& est, msgs::TimeNs t,
                                                  double dt_s) {
  const ManualControlParams& p = params_;
  msgs::AttitudeHeightCommand cmd;
  cmd.t_sample = t;
  const double tilt = p.max_tilt_deg * kRadPerDeg;
  cmd.roll = ShapeStick(rc.roll, p.sticks) * tilt;
  cmd.pitch = ShapeStick(rc.pitch, p.sticks) * tilt;
  yaw_sp_ = WrapPi(yaw_sp_ - ShapeStick(rc.yaw, p.sticks) * p.max_yaw_rate_dps * kRadPerDeg * dt_s);
  cmd.yaw = yaw_sp_;

  StickShapingParams throttle;
  throttle.deadband = p.throttle_deadband;
  throttle.expo = 0.0;
  if (rc.mode == msgs::ManualMode::kStabilized) {
    const double v = std::clamp(rc.throttle, -1.0, 1.0);
    cmd.collective_ratio = v >= 0.0 ? 1.0 + v * (p.max_thrust_ratio - 1.0) : 1.0 + v * (1.0 - p.min_thrust_ratio);
    height_sp_ = est.p_WB.z();  // altitude mode, when it comes, holds from here
  } else {
    const double v = ShapeStick(rc.throttle, throttle);
    const double rate = v >= 0.0 ? v * p.max_climb_mps : v * p.max_descent_mps;
    height_sp_ += rate * dt_s;
    const double z = est.p_WB.z();
    height_sp_ = std::clamp(height_sp_, z - p.max_height_lead_m, z + p.max_height_lead_m);
  }
  cmd.height_m = height_sp_;
  return cmd;
}

}  // namespace boomerang::nav

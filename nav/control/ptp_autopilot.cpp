#include "nav/control/ptp_autopilot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "nav/control/attitude.h"

namespace boomerang::nav {
namespace {

constexpr double kGravity = 9.80665;

}  // namespace

void AccelToTilt(const Eigen::Vector2d& a_W, double yaw, double* roll, double* pitch) {
  // Heading frame: forward (cos yaw, sin yaw), left (-sin yaw, cos yaw). With ZYX angles the
  // thrust axis in that frame is (cos r sin p, -sin r, cos r cos p); holding height, the
  // horizontal acceleration is g (tan p, -tan r / cos p).
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double a_fwd = c * a_W.x() + s * a_W.y();
  const double a_left = -s * a_W.x() + c * a_W.y();
  *pitch = std::atan(a_fwd / kGravity);
  *roll = -std::atan(a_left * std::cos(*pitch) / kGravity);
}

PtpAutopilot::PtpAutopilot(const PtpAutopilotParams& params)
    : params_((ValidateParams("ptp_autopilot", params), params)),
      dt_(1.0 / params_.rate_hz),
      max_tilt_rad_(params_.max_tilt_rad),
      a_max_(kGravity * std::tan(max_tilt_rad_)),
      x_position_(params_.x_position),
      x_speed_(params_.x_speed),
      x_accel_(params_.x_accel),
      north_position_(params_.north_position),
      north_speed_(params_.north_speed),
      north_accel_(params_.north_accel) {}

void PtpAutopilot::Reset() {
  for (Pid* pid : {&x_position_, &x_speed_, &x_accel_, &north_position_, &north_speed_, &north_accel_}) {
    pid->Reset();
  }
  latch_yaw_ = true;
  tilt_limited_ = false;
  accel_command_.setZero();
}

void PtpAutopilot::SetMaxTilt(double max_tilt_rad) {
  if (max_tilt_rad == max_tilt_rad_) return;
  max_tilt_rad_ = max_tilt_rad;
  a_max_ = kGravity * std::tan(max_tilt_rad_);
  // A wind strong enough to need more tilt needs more trim: the speed loops' integral
  // (the profile caps it for the winds the gains were tuned in: 1.5 m/s^2 in `tuned`,
  // which leaves 2.8 m of standing offset in 14 m/s) may take the whole allowance. The
  // tilt limit's conditional integration (HoldIntegral) still keeps it from winding up.
  const bool raised = max_tilt_rad_ > params_.max_tilt_rad;
  constexpr double kNoCap = std::numeric_limits<double>::infinity();
  x_speed_.SetIntegralLimit(raised ? kNoCap : params_.x_speed.integral_limit);
  north_speed_.SetIntegralLimit(raised ? kNoCap : params_.north_speed.integral_limit);
}

void PtpAutopilot::SetDestination(const Eigen::Vector3d& p_W) {
  if (has_destination_ && p_W == destination_) return;
  destination_ = p_W;
  has_destination_ = true;
  Reset();
}

msgs::AttitudeHeightCommand PtpAutopilot::StartCommand(const msgs::NavEstimate& est, msgs::TimeNs t) {
  if (latch_yaw_) {
    yaw_sp_ = params_.yaw_mode == PtpYawMode::kFixed ? params_.yaw_rad : YawZyx(est.q_WB);
    latch_yaw_ = false;
  }
  msgs::AttitudeHeightCommand cmd;
  cmd.t_sample = t;
  cmd.yaw = WrapAngle(yaw_sp_);
  return cmd;
}

msgs::AttitudeHeightCommand PtpAutopilot::Update(const msgs::NavEstimate& est, msgs::TimeNs t) {
  const PtpAutopilotParams& p = params_;
  msgs::AttitudeHeightCommand cmd = StartCommand(est, t);
  cmd.height_m = has_destination_ ? destination_.z() : est.p_WB.z();
  if (!has_destination_ || !est.position_valid) {
    // Nothing to steer by: fly level and restart the cascades cleanly once it comes back.
    for (Pid* pid : {&x_position_, &x_speed_, &x_accel_, &north_position_, &north_speed_, &north_accel_}) {
      pid->Reset();
    }
    tilt_limited_ = false;
    accel_command_.setZero();
    return cmd;
  }

  const double ps = p.position_scale, ss = p.speed_scale;
  // Position loops -> horizontal speed setpoint, capped in m/s.
  Eigen::Vector2d v_sp(x_position_.Update(destination_.x() * ps, est.p_WB.x() * ps, dt_) / ss,
                       north_position_.Update(destination_.y() * ps, est.p_WB.y() * ps, dt_) / ss);
  const double v_norm = v_sp.norm();
  if (v_norm > p.max_speed_mps) v_sp *= p.max_speed_mps / v_norm;
  FlySpeed(v_sp, est, &cmd);
  return cmd;
}

void PtpAutopilot::HoldAt(const Eigen::Vector3d& p_W) {
  destination_ = p_W;
  has_destination_ = true;
  x_position_.Reset();
  north_position_.Reset();
}

msgs::AttitudeHeightCommand PtpAutopilot::UpdateSpeed(const Eigen::Vector2d& v_sp_W, const msgs::NavEstimate& est,
                                                      msgs::TimeNs t) {
  msgs::AttitudeHeightCommand cmd = StartCommand(est, t);
  cmd.height_m = est.p_WB.z();
  has_destination_ = false;  // a destination, when one comes, starts its position loops afresh
  x_position_.Reset();
  north_position_.Reset();
  if (!est.position_valid) {
    Reset();
    return cmd;
  }
  Eigen::Vector2d v_sp = v_sp_W;
  const double v_norm = v_sp.norm();
  if (v_norm > params_.max_speed_mps) v_sp *= params_.max_speed_mps / v_norm;
  FlySpeed(v_sp, est, &cmd);
  return cmd;
}

void PtpAutopilot::FlySpeed(const Eigen::Vector2d& v_sp, const msgs::NavEstimate& est,
                            msgs::AttitudeHeightCommand* cmd) {
  const PtpAutopilotParams& p = params_;
  const double dt = dt_;
  const double ss = p.speed_scale, acs = p.accel_scale;
  // Speed loops -> acceleration setpoints (accel units). Their integrals stand still while
  // the tilt limit cut the last command, so they do not wind up during the long
  // acceleration of a big step, nor skew its direction.
  x_speed_.HoldIntegral(tilt_limited_);
  north_speed_.HoldIntegral(tilt_limited_);
  const double ax_sp = x_speed_.Update(v_sp.x() * ss, est.v_WB.x() * ss, dt);
  const double an_sp = north_speed_.Update(v_sp.y() * ss, est.v_WB.y() * ss, dt);
  // Acceleration loops -> commanded acceleration, m/s^2, capped by the tilt limit.
  Eigen::Vector2d a_cmd(
      p.accel_output_scale * (x_accel_.Update(ax_sp, est.a_WB.x() * acs, dt) + p.accel_feedforward * ax_sp),
      p.accel_output_scale * (north_accel_.Update(an_sp, est.a_WB.y() * acs, dt) + p.accel_feedforward * an_sp));
  const double a_max = a_max_;
  const double a_norm = a_cmd.norm();
  tilt_limited_ = a_norm > a_max;
  if (tilt_limited_) a_cmd *= a_max / a_norm;
  accel_command_ = a_cmd;
  AccelToTilt(a_cmd, YawZyx(est.q_WB), &cmd->roll, &cmd->pitch);
}

}  // namespace boomerang::nav

#include "nav/control/position_control.h"

#include <cmath>

#include "nav/control/attitude.h"
#include "nav/control/stick_shaping.h"

namespace boomerang::nav {

PositionControl::PositionControl(const ManualControlParams& manual, const PtpAutopilotParams& autopilot)
    : params_((ValidateParams("control.manual", manual), manual)), attitude_(params_), autopilot_(autopilot) {}

void PositionControl::Reset(const msgs::NavEstimate& est) {
  attitude_.Reset(est);
  autopilot_.Reset();
  holding_ = false;
}

msgs::AttitudeHeightCommand PositionControl::Update(const msgs::RcFrame& rc, const msgs::NavEstimate& est,
                                                    msgs::TimeNs t) {
  msgs::RcFrame altitude = rc;
  altitude.mode = msgs::ManualMode::kAltitude;
  const msgs::AttitudeHeightCommand yaw_height = attitude_.Update(altitude, est, t, autopilot_.dt());

  const double forward = ShapeStick(rc.pitch, params_.sticks), right = ShapeStick(rc.roll, params_.sticks);
  msgs::AttitudeHeightCommand cmd;
  if (forward != 0.0 || right != 0.0) {
    // Heading frame: forward (cos yaw, sin yaw), right (sin yaw, -cos yaw), ENU.
    const double yaw = YawZyx(est.q_WB), c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector2d v_sp =
        params_.max_speed_mps * Eigen::Vector2d(forward * c + right * s, forward * s - right * c);
    holding_ = false;
    cmd = autopilot_.UpdateSpeed(v_sp, est, t);
  } else if (!holding_) {
    cmd = autopilot_.UpdateSpeed(Eigen::Vector2d::Zero(), est, t);  // braking
    if (est.position_valid && est.v_WB.head<2>().norm() < params_.hold_speed_mps) {
      holding_ = true;
      autopilot_.HoldAt(est.p_WB);
    }
  } else {
    cmd = autopilot_.Update(est, t);
  }
  cmd.yaw = yaw_height.yaw;
  cmd.height_m = yaw_height.height_m;
  return cmd;
}

}  // namespace boomerang::nav

#pragma once
// The paper's point-to-point autopilot (Fig. 5, Table 2): east ("X" in Unity) and north
// ("Z" in Unity) each run a position -> speed -> acceleration cascade; the resulting
// horizontal acceleration becomes a roll/pitch command in the heading frame. Height goes
// straight to the stabiliser (cmd.height_m = destination z). All PIDs reset whenever the
// destination changes.
#include <Eigen/Core>

#include "nav/control/pid.h"
#include "nav/control/ptp_autopilot_params.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

// Horizontal acceleration (ENU, m/s^2) -> roll/pitch (ZYX Euler, rad) at heading `yaw`
// that produce it in level flight: pitch = atan(a_fwd / g), roll = -atan(a_left cos(pitch) / g).
void AccelToTilt(const Eigen::Vector2d& a_W, double yaw, double* roll, double* pitch);

class PtpAutopilot {
 public:
  explicit PtpAutopilot(const PtpAutopilotParams& params);

  // Resets all six PIDs when p_W differs from the current destination (or none is set).
  void SetDestination(const Eigen::Vector3d& p_W);
  bool has_destination() const { return has_destination_; }
  const Eigen::Vector3d& destination() const { return destination_; }

  // One control step. Without a destination, or while est.position_valid is false, it
  // commands level attitude at the current height (no destination) or the destination
  // height, and the horizontal PIDs are reset so they restart cleanly.
  msgs::AttitudeHeightCommand Update(const msgs::NavEstimate& est, msgs::TimeNs t);

  void Reset();

  // The position-mode pair (nav/control/position_control.h):
  // one step of the speed and acceleration loops toward a horizontal speed set point
  // (ENU m/s, capped at max_speed_mps), without a destination (the position loops are
  // reset and the next destination starts them afresh); the yaw as Update holds it, the
  // height the estimate's (the caller sets its own).
  msgs::AttitudeHeightCommand UpdateSpeed(const Eigen::Vector2d& v_sp_W, const msgs::NavEstimate& est, msgs::TimeNs t);
  // A destination set without resetting the speed and acceleration loops: the switch from
  // UpdateSpeed to holding a position keeps the wind's trim in the speed loops' integrals.
  void HoldAt(const Eigen::Vector3d& p_W);

  // The cap on the commanded tilt from now on (the headway guard raises it in a strong
  // wind), rad; params().max_tilt_rad until then. Above it, the speed loops' integral
  // is no longer capped (the wind's trim may use the whole allowance).
  void SetMaxTilt(double max_tilt_rad);
  double max_tilt_rad() const { return max_tilt_rad_; }

  const PtpAutopilotParams& params() const { return params_; }
  // The last commanded horizontal acceleration, ENU m/s^2 (after the tilt cap).
  const Eigen::Vector2d& accel_command() const { return accel_command_; }
  double dt() const { return dt_; }

 private:
  // A command stamped t with the held yaw (latched from the estimate when due).
  msgs::AttitudeHeightCommand StartCommand(const msgs::NavEstimate& est, msgs::TimeNs t);
  // The speed and acceleration loops: v_sp (ENU m/s) to cmd's roll and pitch.
  void FlySpeed(const Eigen::Vector2d& v_sp, const msgs::NavEstimate& est, msgs::AttitudeHeightCommand* cmd);

  PtpAutopilotParams params_;
  double dt_;
  double max_tilt_rad_;
  double a_max_;  // m/s^2, the horizontal acceleration at max_tilt_rad_
  Pid x_position_, x_speed_, x_accel_, north_position_, north_speed_, north_accel_;
  bool has_destination_ = false;
  Eigen::Vector3d destination_ = Eigen::Vector3d::Zero();
  bool latch_yaw_ = true;
  bool tilt_limited_ = false;  // the last command was cut to the tilt limit
  double yaw_sp_ = 0.0;
  Eigen::Vector2d accel_command_ = Eigen::Vector2d::Zero();
};

}  // namespace boomerang::nav

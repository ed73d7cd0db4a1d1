#pragma once
// The paper's point-to-point autopilot (Fig. 5, Table 2): east ("X" in Unity) and north
// ("Z" in Unity) each run a position -> speed -> acceleration cascade; the resulting
// horizontal acceleration becomes a roll/pitch command in the heading frame. Height goes
// straight to the stabiliser (cmd.height_m = destination z). All PIDs reset whenever the
// destination changes.
#include <Eigen/Core>

#include "nav/control/pid.h"
#include "rig/msgs/control.h"
#include "rig/msgs/estimate.h"
#include "rig/msgs/time.h"

namespace boomerang::nav {

enum class PtpYawMode {
  kFixed,        // hold yaw_rad (default)
  kHoldCurrent,  // hold the yaw estimated at the first Update after each destination change
};

struct PtpAutopilotParams {
  PidParams x_position;      // east: in position (position units), out speed setpoint (speed units)
  PidParams x_speed;         // east: in speed (speed units), out accel setpoint (accel units)
  PidParams x_accel;         // east: in accel (accel units), out command (see accel_output_scale)
  PidParams north_position;  // north: as east
  PidParams north_speed;
  PidParams north_accel;
  double rate_hz = 100.0;       // Update rate, Hz, (0, 10000]; dt = 1/rate_hz
  double max_speed_mps = 8.0;   // cap on the horizontal speed setpoint's magnitude, m/s, > 0
  double max_tilt_rad = 0.35;   // cap on the commanded tilt, rad, (0, pi/2)
  PtpYawMode yaw_mode = PtpYawMode::kFixed;
  double yaw_rad = 0.0;         // yaw held in kFixed mode, rad (ENU: 0 = facing east)
  double position_scale = 1.0;  // position-loop input units per m, > 0
  double speed_scale = 1.0;     // speed-loop input units per m/s, > 0
  double accel_scale = 1.0;     // accel-loop input units per m/s^2, > 0
  // Added to the accel-loop output: this times its setpoint (>= 0; 0 = pure feedback).
  double accel_feedforward = 0.0;
  // Commanded horizontal acceleration, m/s^2, per accel-loop output unit, > 0.
  double accel_output_scale = 1.0;
};

void ValidatePtpAutopilotParams(const PtpAutopilotParams& p);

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

  const PtpAutopilotParams& params() const { return params_; }
  // The last commanded horizontal acceleration, ENU m/s^2 (after the tilt cap).
  const Eigen::Vector2d& accel_command() const { return accel_command_; }
  double dt() const { return dt_; }

 private:
  PtpAutopilotParams params_;
  double dt_;
  double a_max_;  // m/s^2, the horizontal acceleration at max_tilt_rad
  Pid x_position_, x_speed_, x_accel_, north_position_, north_speed_, north_accel_;
  bool has_destination_ = false;
  Eigen::Vector3d destination_ = Eigen::Vector3d::Zero();
  bool latch_yaw_ = true;
  bool tilt_limited_ = false;  // the last command was cut to the tilt limit
  double yaw_sp_ = 0.0;
  Eigen::Vector2d accel_command_ = Eigen::Vector2d::Zero();
};

}  // namespace boomerang::nav

#pragma once
// The point-to-point autopilot's six PIDs, caps and units (nav/control/ptp_autopilot.h).
#include "nav/control/pid_params.h"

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

}  // namespace boomerang::nav

#pragma once
// The point-to-point autopilot's six PIDs, caps and units (nav/control/ptp_autopilot.h).
#include "nav/control/pid_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

enum class PtpYawMode {
  kFixed,        // hold yaw_rad (default)
  kHoldCurrent,  // hold the yaw estimated at the first Update after each destination change
};

inline const EnumNames<PtpYawMode> kPtpYawModeNames = {{"fixed", PtpYawMode::kFixed},
                                                       {"hold_current", PtpYawMode::kHoldCurrent}};

struct PtpAutopilotParams {
  PidParams x_position;      // east: in position (position units), out speed setpoint (speed units)
  PidParams x_speed;         // east: in speed (speed units), out accel setpoint (accel units)
  PidParams x_accel;         // east: in accel (accel units), out command (see accel_output_scale)
  PidParams north_position;  // north: as east
  PidParams north_speed;
  PidParams north_accel;
  double rate_hz = 100.0;      // Update rate, Hz; dt = 1/rate_hz
  double max_speed_mps = 8.0;  // cap on the horizontal speed setpoint's magnitude, m/s
  double max_tilt_rad = 0.35;  // cap on the commanded tilt, rad (YAML: max_tilt_deg)
  PtpYawMode yaw_mode = PtpYawMode::kFixed;
  double yaw_rad = 0.0;         // yaw held in kFixed mode, rad (ENU: 0 = facing east)
  double position_scale = 1.0;  // position-loop input units per m
  double speed_scale = 1.0;     // speed-loop input units per m/s
  double accel_scale = 1.0;     // accel-loop input units per m/s^2
  // Added to the accel-loop output: this times its setpoint (0 = pure feedback).
  double accel_feedforward = 0.0;
  // Commanded horizontal acceleration, m/s^2, per accel-loop output unit.
  double accel_output_scale = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("x_position", x_position);
    a->Section("x_speed", x_speed);
    a->Section("x_accel", x_accel);
    a->Section("north_position", north_position);
    a->Section("north_speed", north_speed);
    a->Section("north_accel", north_accel);
    a->Visit("rate_hz", rate_hz, "Hz", Range::Above(0, 10000));
    a->Visit("max_speed_mps", max_speed_mps, "m/s", Range::Positive());
    a->Visit("max_tilt_deg", max_tilt_rad, "deg", Range::Between(1e-6, 89.999), kRadPerDeg);
    a->Enum("yaw_mode", yaw_mode, kPtpYawModeNames);
    a->Derived("yaw_rad", yaw_rad, "rad", Range::Any(), "home.yaw_deg");
    a->Visit("position_scale", position_scale, "per m", Range::Positive());
    a->Visit("speed_scale", speed_scale, "per m/s", Range::Positive());
    a->Visit("accel_scale", accel_scale, "per m/s^2", Range::Positive());
    a->Visit("accel_feedforward", accel_feedforward, "", Range::NonNegative());
    a->Visit("accel_output_scale", accel_output_scale, "m/s^2", Range::Positive());
  }
};

}  // namespace boomerang::nav

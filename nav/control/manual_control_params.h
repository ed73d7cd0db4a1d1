#pragma once
// The flight controller's manual modes (nav/control/manual_control.h). The
// PX4 parameters each mirrors are named; the defaults are milder than PX4's, for a
// Phantom-class camera drone.
#include "nav/control/stick_shaping.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct ManualControlParams {
  StickShapingParams sticks;                      // roll, pitch and yaw
  double throttle_deadband = 0.1;                 // the assisted modes' hover band around the centre (MPC_HOLD_DZ)
  double max_tilt_rad = 25.0 * kRadPerDeg;        // full roll or pitch stick (MPC_MAN_TILT_MAX)
  double max_yaw_rate_radps = 90.0 * kRadPerDeg;  // full yaw stick (MPC_MAN_Y_MAX)
  double max_climb_mps = 3.0;                     // full throttle up, altitude mode (MPC_Z_VEL_MAX_UP)
  double max_descent_mps = 1.5;                   // full throttle down (MPC_Z_VEL_MAX_DN)
  // Altitude mode: the height set point never leads the estimate by more than this (it
  // waits for a vehicle that cannot climb as fast as asked), m. The tuned height loop
  // asks 1.2 m/s per metre of error: 3 m lets it climb at the 3 m/s asked (2 m held it
  // to 2.4 m/s).
  double max_height_lead_m = 3.0;
  // Stabilized mode: the collective thrust over the hover thrust at the throttle's
  // bottom, centre and top (linear between; MPC_MANTHR_MIN, MPC_THR_HOVER).
  double min_thrust_ratio = 0.2;
  double max_thrust_ratio = 1.8;
  // Position mode: full roll or pitch stick asks for this horizontal speed in the heading
  // frame (MPC_VEL_MANUAL), m/s; released, the vehicle brakes and, once slower than
  // hold_speed_mps, holds the position it has then (MPC_HOLD_MAX_XY), m/s.
  double max_speed_mps = 5.0;
  double hold_speed_mps = 0.5;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("sticks", sticks);
    a->Visit("throttle_deadband", throttle_deadband, "", Range::Below(0, 1));
    a->Visit("max_tilt_deg", max_tilt_rad, "deg", Range::Above(0, 60), kRadPerDeg);
    a->Visit("max_yaw_rate_dps", max_yaw_rate_radps, "deg/s", Range::Positive(), kRadPerDeg);
    a->Visit("max_climb_mps", max_climb_mps, "m/s", Range::Positive());
    a->Visit("max_descent_mps", max_descent_mps, "m/s", Range::Positive());
    a->Visit("max_height_lead_m", max_height_lead_m, "m", Range::Positive());
    a->Visit("min_thrust_ratio", min_thrust_ratio, "", Range::Between(0, 1));
    a->Visit("max_thrust_ratio", max_thrust_ratio, "", Range::Between(1, 10));
    a->Visit("max_speed_mps", max_speed_mps, "m/s", Range::Positive());
    a->Visit("hold_speed_mps", hold_speed_mps, "m/s", Range::Positive());
  }
};

}  // namespace boomerang::nav

#pragma once
// The attitude-level manual modes: the pilot's sticks (rig/base/msgs/sensors.h RcFrame)
// to the command a stabiliser flies, on the estimate of the computer that flies them
// (the flight controller's own AHRS and height filter with two computers; the nav's in
// one stack).
//
//   stabilized: roll and pitch sticks to tilt angles (max_tilt_deg at full deflection),
//               yaw stick to a yaw rate, throttle to the collective thrust directly
//               (min_thrust_ratio .. 1 at the centre .. max_thrust_ratio);
//   altitude:   the same attitude; throttle to a climb rate (max_climb_mps up,
//               max_descent_mps down, zero in the centre's band: the height holds);
//   position:   not here: it needs a position, so the companion flies it
//               (nav/control/position_control.h); the FC flies the companion's command.
//
// Signs: roll right and pitch forward (nose down) accelerate the vehicle right and
// forward, as the autopilot's commands do (nav/control/ptp_autopilot.cpp); the yaw stick
// turns clockwise seen from above (yaw, counter-clockwise in ENU, decreases).
// Entering a mode starts the yaw and height set points where the vehicle is (Reset),
// so a switch in flight is no jump.
#include "nav/control/manual_control_params.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/sensors.h"

namespace boomerang::nav {

class ManualControl {
 public:
  // Throws ParamError for params out of range.
  explicit ManualControl(const ManualControlParams& params);

  // The set points start from the estimate (at a mode switch, at arming).
  void Reset(const msgs::NavEstimate& est);
  // One stabiliser step of dt_s in rc.mode (stabilized or altitude).
  msgs::AttitudeHeightCommand Update(const msgs::RcFrame& rc, const msgs::NavEstimate& est, msgs::TimeNs t,
                                     double dt_s);

 private:
  ManualControlParams params_;
  StickShapingParams throttle_;  // the altitude mode's: the hold band, no expo
  double yaw_sp_ = 0.0;
  double height_sp_ = 0.0;
};

}  // namespace boomerang::nav

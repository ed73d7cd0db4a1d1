#pragma once
// The land detector's thresholds (nav/mission/land_detector.h). In a scenario they are
// keys of the `mission:` mapping.
#include "rig/base/params.h"

namespace boomerang::nav {

struct LandDetectorParams {
  double touchdown_height_m = 0.3;   // below this (estimated) the drone is near the ground, m
  double touchdown_speed_mps = 0.3;  // ... and slower than this vertically
  double touchdown_confirm_s = 0.5;  // ... for this long => motors off, landed
  // Also landed: the height setpoint this far below the estimate while the vehicle no
  // longer descends (the ground holds it up, whatever the barometer says), m.
  double touchdown_setpoint_gap_m = 1.0;
  // On ground contact (slower than touchdown_speed_mps where the ground would stop the
  // vehicle: at the ground, or held up that far above the setpoint) the collective's cap
  // falls from the hover thrust to zero over this long, s. So a slow height loop
  // (the paper's) cannot keep the vehicle skating over the ground at hover thrust
  // (PX4 cuts the thrust at ground contact); in the air the descent it starts ends
  // the contact, and the cap goes.
  double touchdown_thrust_ramp_s = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("touchdown_height_m", touchdown_height_m, "m", Range::Positive());
    a->Visit("touchdown_speed_mps", touchdown_speed_mps, "m/s", Range::Positive());
    a->Visit("touchdown_confirm_s", touchdown_confirm_s, "s", Range::NonNegative());
    a->Visit("touchdown_setpoint_gap_m", touchdown_setpoint_gap_m, "m", Range::Positive());
    a->Visit("touchdown_thrust_ramp_s", touchdown_thrust_ramp_s, "s", Range::Positive());
  }
};

}  // namespace boomerang::nav

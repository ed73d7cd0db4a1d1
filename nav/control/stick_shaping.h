#pragma once
// A stick's raw deflection (-1..1) to the command fraction a mode flies: a deadband
// around the centre (a stick at rest is never exactly centred), rescaled so the command
// still reaches full deflection, then expo (fine control near the centre, full authority
// at the ends). PX4's math::expo_deadzone (MPC_HOLD_DZ, MPC_XY_MAN_EXPO) is the model:
//   deadzone(v) = sign(v) (|v| - d) / (1 - d) outside the deadband, 0 inside;
//   expo(v)     = (1 - e) v + e v^3.
#include "rig/base/params.h"

namespace boomerang::nav {

struct StickShapingParams {
  double deadband = 0.05;  // of full deflection
  double expo = 0.3;       // 0: linear, 1: cubic

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("deadband", deadband, "", Range::Below(0, 1));
    a->Visit("expo", expo, "", Range::Between(0, 1));
  }
};

// The shaped command in -1..1 (the input is clamped to -1..1 first).
double ShapeStick(double v, const StickShapingParams& p);
// The deflection that gives `command` (clamped to -1..1): ShapeStick(UnshapeStick(c)) = c
// to 1e-12; 0 for 0 (a scripted or synthetic pilot's stick for a wanted rate or speed).
double UnshapeStick(double command, const StickShapingParams& p);

}  // namespace boomerang::nav

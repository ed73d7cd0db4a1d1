#pragma once
// The lost-position failsafe's bounds (nav/mission/lost_position_guard.h). In a scenario
// they are the `mission.lost:` mapping.
#include "rig/base/params.h"

namespace boomerang::nav {

struct LostPositionGuardParams {
  bool enabled = true;
  // Declared lost, the vehicle climbs this much (a wider view of the ground for the map
  // to catch) ...
  double climb_m = 20.0;
  // ... and waits this long for a fix to bring the estimate back; then it lands where it
  // is, s.
  double reacquire_s = 30.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("climb_m", climb_m, "m", Range::NonNegative());
    a->Visit("reacquire_s", reacquire_s, "s", Range::NonNegative());
  }
};

}  // namespace boomerang::nav

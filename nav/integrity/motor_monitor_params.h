#pragma once
// The motor monitor's bounds (nav/integrity/motor_monitor.h). In a scenario: `nav.motors:`.
#include "rig/base/params.h"

namespace boomerang::nav {

struct MotorMonitorParams {
  bool enabled = true;
  // Each motor's command is averaged over this time constant (a manoeuvre's differential
  // lasts a fraction of a second; a weak motor's lasts), s.
  double window_s = 1.0;
  // A motor whose average command exceeds the mean of the others' by this fraction is
  // being asked for thrust it does not give. A healthy quad in steady flight shares its
  // thrust evenly; a motor that lost a quarter of its thrust needs about 15 % more power.
  double imbalance = 0.15;
  // ... for this long, in flight: the motor is failing, s.
  double after_s = 2.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("window_s", window_s, "s", Range::Positive());
    a->Visit("imbalance", imbalance, "", Range::Positive());
    a->Visit("after_s", after_s, "s", Range::Positive());
  }
};

}  // namespace boomerang::nav

#pragma once
// The sensor and motor failsafes (docs/failsafes.md). In a scenario: `mission.faults:`.
#include "rig/base/params.h"

namespace boomerang::nav {

struct FaultFailsafeParams {
  bool enabled = true;
  // A sensor the flight cannot do without (the IMU stuck or silent, the barometer stuck
  // or silent) failing its check this long in flight: land in place (reason sensor), s.
  double critical_after_s = 1.0;
  // Leave a failing magnetometer (stuck, silent, wrong strength) or barometer (stuck)
  // out of the filter while its check fails.
  bool exclude_mag = true;
  bool exclude_baro = true;
  // The motor monitor's verdict (nav.motors) lands in place (reason motor), the tilt
  // held to this, deg.
  double motor_max_tilt_deg = 10.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("critical_after_s", critical_after_s, "s", Range::Positive());
    a->Visit("exclude_mag", exclude_mag);
    a->Visit("exclude_baro", exclude_baro);
    a->Visit("motor_max_tilt_deg", motor_max_tilt_deg, "deg", Range::Above(0, 45));
  }
};

}  // namespace boomerang::nav

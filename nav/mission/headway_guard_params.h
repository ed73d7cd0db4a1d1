#pragma once
// The wind-beyond-authority failsafe's thresholds (nav/mission/headway_guard.h). In a
// scenario they are the `mission.headway:` mapping.
#include "rig/base/params.h"

namespace boomerang::nav {

struct HeadwayGuardParams {
  bool enabled = true;
  // Headway is lost when the vehicle closes on its target slower than this, averaged
  // over window_s, m/s.
  double min_progress_mps = 1.0;
  double window_s = 8.0;  // s of estimated track each judgement averages over
  // Only judged this far or farther from the target: near it the autopilot slows on
  // purpose, m.
  double min_distance_m = 15.0;
  // Each loss of headway raises the autopilot's tilt allowance by this much ...
  double tilt_step_rad = 5.0 * kRadPerDeg;
  // ... up to this, the airframe's limit for it (below the stabiliser's own clamp, with
  // thrust left to hold height: 30 deg needs 1/cos 30 = 1.15 of the hover thrust), rad.
  double max_tilt_rad = 30.0 * kRadPerDeg;
  // Headway still lost at the full allowance: the target height falls to this, above
  // take-off, where the wind is weaker (the wind's height profile); still lost there,
  // the vehicle lands where it is, m.
  double floor_height_m = 40.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("min_progress_mps", min_progress_mps, "m/s", Range::Positive());
    a->Visit("window_s", window_s, "s", Range::Between(1, 600));
    a->Visit("min_distance_m", min_distance_m, "m", Range::Positive());
    a->Visit("tilt_step_deg", tilt_step_rad, "deg", Range::Between(0.1, 45), kRadPerDeg);
    a->Visit("max_tilt_deg", max_tilt_rad, "deg", Range::Between(1, 60), kRadPerDeg);
    a->Visit("floor_height_m", floor_height_m, "m", Range::Positive());
  }
};

}  // namespace boomerang::nav

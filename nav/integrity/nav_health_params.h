#pragma once
// The integrity monitor's bounds (nav/integrity/nav_health.h). In a scenario: `nav.health:`.
#include "rig/base/params.h"

namespace boomerang::nav {

struct NavHealthParams {
  // The filter's own horizontal 1-sigma (the larger axis): past the first bound the
  // estimate is degraded (the autopilot's own steering bound,
  // estimator.position_valid_sigma_m, is 5 m), past the second it is lost, m.
  double degraded_sigma_m = 5.0;
  double lost_sigma_m = 50.0;
  // In flight with no horizontal position fused (GPS or a map fix) for this long:
  // degraded, s.
  double degraded_after_s = 10.0;
  // ... and with no horizontal aiding of any kind (position or odometry velocity) for
  // this long: lost (pure inertial dead reckoning drifts with the square of time), s.
  // Beyond jammer_loiter's planned 60 s hold on dead reckoning.
  double lost_after_s = 90.0;
  // Map fixes' innovation consistency: the mean NIS (2 degrees of freedom) of the last
  // nis_window fixes offered to the filter (refused ones included, each capped at 100)
  // above this is inconsistent: degraded. A consistent filter's mean of 20 stays under
  // the chi-square(40)/20 99.9 % point, 3.70; the bound leaves room for the localiser's
  // covariance being an approximation (no healthy flight of docs/failsafes.md crossed it).
  int nis_window = 20;
  double nis_mean_bound = 6.0;
  // A sensor whose samples repeat bit for bit this many times in flight is stuck (a
  // real one's noise never repeats): degraded, and named.
  int stuck_samples = 25;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("degraded_sigma_m", degraded_sigma_m, "m", Range::Positive());
    a->Visit("lost_sigma_m", lost_sigma_m, "m", Range::Positive());
    a->Check(lost_sigma_m >= degraded_sigma_m, "lost_sigma_m", "must be >= degraded_sigma_m");
    a->Visit("degraded_after_s", degraded_after_s, "s", Range::Positive());
    a->Visit("lost_after_s", lost_after_s, "s", Range::Positive());
    a->Visit("nis_window", nis_window, "", Range::Between(2, 1000));
    a->Visit("nis_mean_bound", nis_mean_bound, "", Range::Positive());
    a->Visit("stuck_samples", stuck_samples, "", Range::Between(2, 100000));
  }
};

}  // namespace boomerang::nav

#pragma once
// The lost-position failsafe: once the integrity monitor (nav/integrity/nav_health.h)
// says the horizontal estimate has no support, the mission stops flying toward its
// target on it. The autopilot already flies level once the estimate's sigma is past its
// steering bound; this guard
//   1 climbs climb_m, for a wider view, and waits reacquire_s for a map fix to bring the
//     estimate back (then the mission goes on from where it was, at its own height);
//   2 failing that, lands where it is, a level, controlled descent: `ending: short`,
//     reason `lost`;
// and when the camera cannot bring a fix back (none, or silent, frozen, dark or
// blinded), it lands at once: waiting would only drift.
// PX4's analogue is the position-loss failsafe (COM_POSCTL_NAVL: land, or descend in
// altitude mode); ArduPilot's the EKF failsafe (FS_EKF_ACTION: land). Not in a jam hold:
// a hold on dead reckoning is the mission's plan, bounded by its own jam_hold_s.
#include <string>

#include "nav/mission/lost_position_guard_params.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/status.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

enum class LostAction { kNone, kClimb, kResume, kLand, kLandBlind };

class LostPositionGuard {
 public:
  explicit LostPositionGuard(const LostPositionGuardParams& params);

  // One autopilot step with the monitor's status, the mission's mode and whether the
  // camera could give a fix.
  LostAction Update(msgs::NavHealthState health, msgs::NavState mode, msgs::TimeNs t, bool camera_usable = true);
  bool reacquiring() const { return lost_since_ >= 0; }

 private:
  LostPositionGuardParams params_;
  msgs::TimeNs lost_since_ = -1;
  bool landed_ = false;
};

}  // namespace boomerang::nav

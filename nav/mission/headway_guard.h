#pragma once
// The wind-beyond-authority failsafe: watches the estimated progress toward the mission's
// target and, when the vehicle stops closing on it (a wind stronger than the tilt
// allowance can fly against), escalates one step per judgement window:
//   1 raise the autopilot's tilt allowance, tilt_step at a time, up to max_tilt
//     (ArduPilot's ANGLE_MAX is the limit; PX4 has no automatic raise: its MPC_TILTMAX_AIR
//     is fixed and the vehicle drifts);
//   2 descend to floor_height, where the wind's height profile blows weaker;
//   3 land where it is, short of the target, instead of drifting off the map
//     (ArduPilot's and PX4's "land" failsafe action).
// Pure logic on the estimate: never the truth, never the wind itself.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "nav/mission/headway_guard_params.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

enum class HeadwayAction { kNone, kRaiseTilt, kDescend, kLand };

struct HeadwayAdvice {
  HeadwayAction action = HeadwayAction::kNone;  // what this step decided (kNone most steps)
  double max_tilt_rad = 0.0;                    // the allowance to fly with from now on
  std::string reason;                           // for the mission's events, when action != kNone
};

class HeadwayGuard {
 public:
  // base_tilt_rad: the autopilot's own allowance (the route's), where the guard starts.
  HeadwayGuard(const HeadwayGuardParams& params, double base_tilt_rad);

  // One autopilot step. judged: the mission flies toward target_W now (not on the ground,
  // not landing) and the estimate steers; otherwise the window restarts. Headway is lost
  // when the vehicle, min_distance_m or farther from the target, closes on it slower than
  // min_progress_mps over the window.
  const HeadwayAdvice& Update(const msgs::NavEstimate& est, const Eigen::Vector2d& target_W, bool judged,
                              msgs::TimeNs t);

  double max_tilt_rad() const { return advice_.max_tilt_rad; }
  bool descending() const { return descending_; }

 private:
  struct Sample {
    msgs::TimeNs t;
    double distance_m;
  };
  void Restart();

  HeadwayGuardParams params_;
  HeadwayAdvice advice_;
  std::vector<Sample> window_;  // one sample a second, oldest first
  Eigen::Vector2d target_W_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  msgs::TimeNs grace_until_ = 0;  // no samples before this (a target's first window)
  bool descending_ = false;
  bool landing_ = false;
};

}  // namespace boomerang::nav

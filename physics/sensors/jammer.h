#pragma once
// The electromagnetic jammer of the paper: a vertical cylinder (a disc in x, y, unbounded
// in height) inside which GPS and/or the radio link are gone during a time window.
// Deterministic, no randomness. Its one piece of state is the switch-on latch: a jammer
// may be switched on when the vehicle first gets far enough from its take-off point
// (an adversary who waits for the drone to come; Monte Carlo trials place the meeting
// point this way).
#include <Eigen/Core>
#include <limits>

#include "rig/base/msgs/time.h"
#include "rig/base/params.h"

namespace boomerang::physics {

struct JammerParams {
  // Whether there is a jammer at all. Off by default: a scenario places one.
  bool enabled = false;
  // Centre in world ENU, m. Only x (east) and y (north) are used.
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  // Radius of the jammed disc, m. >= 0. A point exactly on the edge is jammed.
  double radius_m = 300.0;
  // Jamming from this sim time on, s (inclusive). >= 0.
  double start_time_s = 0.0;
  // Jamming until this sim time, s (exclusive). >= start_time_s; +inf (YAML .inf): never ends.
  double end_time_s = std::numeric_limits<double>::infinity();
  // > 0: the jammer switches on (and stays on) the first time the vehicle is at least
  // this far, horizontally, from switch_on_origin_W, and not before start_time_s. m, >= 0;
  // 0 = no such condition.
  double switch_on_distance_m = 0.0;
  // Where that distance is measured from, world ENU, m: the scenario sets the take-off point.
  Eigen::Vector2d switch_on_origin_W = Eigen::Vector2d::Zero();
  // What it takes away.
  bool jams_gps = true;
  bool jams_rc = true;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("center_m", center_W, "m", Range::Any(), VectorShape::kXyOrXyz);
    a->Visit("radius_m", radius_m, "m", Range::NonNegative());
    a->Visit("start_time_s", start_time_s, "s", Range::Between(0, 9e9));
    a->Visit("end_time_s", end_time_s, "s", Range::NonNegative().OrInfinite());
    a->Check(end_time_s >= start_time_s, "end_time_s", "must not be before start_time_s");
    a->Visit("switch_on_distance_m", switch_on_distance_m, "m", Range::NonNegative());
    a->Derived("switch_on_origin_W", switch_on_origin_W, "m", Range::Any(), "home.position_m");
    a->Visit("jams_gps", jams_gps);
    a->Visit("jams_rc", jams_rc);
  }
};

class Jammer {
 public:
  // Throws std::invalid_argument for a field out of range.
  explicit Jammer(const JammerParams& params);

  // Feeds the vehicle's true position at time t (every tick, before the sensors sample):
  // latches the switch-on when the distance condition is met.
  void Observe(const Eigen::Vector3d& p_W, msgs::TimeNs t) {
    if (switched_on_ns_ >= 0 || params_.switch_on_distance_m <= 0.0 || t < start_ns_) return;
    if ((p_W.head<2>() - params_.switch_on_origin_W).squaredNorm() >= switch_distance2_) switched_on_ns_ = t;
  }
  // When the distance condition switched it on, ns; -1 before that (or without one).
  msgs::TimeNs switched_on_ns() const { return switched_on_ns_; }

  // True when enabled, start <= t < end, switched on (where a switch-on distance is set),
  // and the horizontal distance from p_W to the centre is <= radius_m.
  bool IsJamming(const Eigen::Vector3d& p_W, msgs::TimeNs t) const;
  bool JamsGps(const Eigen::Vector3d& p_W, msgs::TimeNs t) const { return params_.jams_gps && IsJamming(p_W, t); }
  bool JamsRc(const Eigen::Vector3d& p_W, msgs::TimeNs t) const { return params_.jams_rc && IsJamming(p_W, t); }

  const JammerParams& params() const { return params_; }

 private:
  JammerParams params_;
  msgs::TimeNs start_ns_ = 0;
  msgs::TimeNs end_ns_ = 0;  // int64 max when the window never ends
  double switch_distance2_ = 0.0;
  msgs::TimeNs switched_on_ns_ = -1;
};

}  // namespace boomerang::physics

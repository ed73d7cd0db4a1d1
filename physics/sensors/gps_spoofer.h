#pragma once
// A GPS spoofer: from start_time_s the receiver reports a position pulled away from the
// truth by `offset_m` (reached over ramp_s; 0 = a jump), and the matching velocity while
// it ramps. The fix still looks healthy (has_fix, accuracy): only a second opinion, the
// camera's map, can tell. Pure and deterministic.
#include <Eigen/Core>

#include "rig/base/msgs/sensors.h"
#include "rig/base/params.h"

namespace boomerang::physics {

struct GpsSpooferParams {
  bool enabled = false;
  double start_time_s = 0.0;                           // s, >= 0
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // east, north, m
  double ramp_s = 0.0;                                 // s to reach the offset, >= 0 (0: a jump)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("offset_m", offset_m, "m", Range::Any());
    a->Visit("start_time_s", start_time_s, "s", Range::Between(0, 9e9));
    a->Visit("ramp_s", ramp_s, "s", Range::NonNegative());
  }
};

class GpsSpoofer {
 public:
  // Throws std::invalid_argument for a field out of range.
  explicit GpsSpoofer(const GpsSpooferParams& params);

  // The fix as the spoofed receiver reports it (a fix without a position is left alone).
  msgs::GpsFix Apply(const msgs::GpsFix& fix) const;
  // The position offset it imposes at t.
  Eigen::Vector2d OffsetAt(msgs::TimeNs t) const;

 private:
  GpsSpooferParams params_;
};

}  // namespace boomerang::physics

#pragma once
// The simulation clock: an integer tick counter. One tick is one physics step.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "rig/base/msgs/time.h"

namespace boomerang::rig {

class Clock {
 public:
  // physics_rate_hz must divide one second into whole nanoseconds.
  explicit Clock(int physics_rate_hz);

  int physics_rate_hz() const { return rate_hz_; }
  msgs::TimeNs tick_ns() const { return tick_ns_; }
  double dt_s() const { return static_cast<double>(tick_ns_) * 1e-9; }

  std::int64_t tick() const { return tick_; }
  msgs::TimeNs now() const { return tick_ * tick_ns_; }
  void Advance() { ++tick_; }

  std::int64_t TicksFor(double seconds) const;

 private:
  int rate_hz_;
  msgs::TimeNs tick_ns_;
  std::int64_t tick_ = 0;
};

}  // namespace boomerang::rig

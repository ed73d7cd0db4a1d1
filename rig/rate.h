#pragma once
// A task rate on the physics clock: a task at rate_hz runs every physics_rate/rate_hz
// ticks. A rate that does not divide the physics rate is an error, never rounded.
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "rig/base/bad_input.h"

namespace boomerang::rig {

class RateError : public BadInput {
 public:
  using BadInput::BadInput;
};

class TaskRate {
 public:
  TaskRate() = default;
  // `name` is used in the error message ("imu rate 300 Hz does not divide ...").
  TaskRate(const std::string& name, double rate_hz, int physics_rate_hz, std::int64_t phase_ticks = 0);

  // tick >= phase and (tick - phase) % period == 0. Asked for every task at every tick, so
  // without a division: with period = odd << shift, n is a multiple of period iff
  // rotr(n * odd^-1 mod 2^64, shift) <= (2^64 - 1) / period (Granlund and Montgomery 1994,
  // Hacker's Delight 10-17; what compilers emit for a constant divisor).
  bool Due(std::int64_t tick) const {
    if (period_ == 0 || tick < phase_) return false;
    const auto n = static_cast<std::uint64_t>(tick - phase_);
    return std::rotr(n * inverse_, shift_) <= limit_;
  }
  std::int64_t period_ticks() const { return period_; }

 private:
  std::int64_t period_ = 0;
  std::int64_t phase_ = 0;
  std::uint64_t inverse_ = 0;  // the odd part of period_, inverted mod 2^64
  int shift_ = 0;              // trailing zero bits of period_
  std::uint64_t limit_ = 0;    // (2^64 - 1) / period_
};

}  // namespace boomerang::rig

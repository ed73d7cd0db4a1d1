#include "rig/rate.h"

#include <bit>
#include <cmath>
#include <sstream>

namespace boomerang::rig {

TaskRate::TaskRate(const std::string& name, double rate_hz, int physics_rate_hz, std::int64_t phase_ticks) {
  const double ratio = physics_rate_hz / rate_hz;
  const auto period = static_cast<std::int64_t>(std::llround(ratio));
  if (!(rate_hz > 0) || rate_hz > physics_rate_hz || period < 1 ||
      std::abs(ratio - static_cast<double>(period)) > 1e-9 * ratio) {
    std::ostringstream os;
    os << name << " rate " << rate_hz << " Hz does not divide the physics rate " << physics_rate_hz << " Hz";
    throw RateError(os.str());
  }
  period_ = period;
  phase_ = phase_ticks % period;
  const auto d = static_cast<std::uint64_t>(period);
  shift_ = std::countr_zero(d);
  const std::uint64_t odd = d >> shift_;
  // Newton's iteration for the inverse mod 2^64: odd * odd = 1 mod 8 (3 bits), and each
  // step doubles the bits that are right: 6, 12, 24, 48, 96.
  std::uint64_t inv = odd;
  for (int i = 0; i < 5; ++i) inv *= 2 - odd * inv;
  inverse_ = inv;
  limit_ = ~std::uint64_t{0} / d;
}

}  // namespace boomerang::rig

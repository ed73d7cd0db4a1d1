#include "physics/sensors/barometer.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "physics/sensors/isa.h"

namespace boomerang::physics {

Barometer::Barometer(const BarometerParams& params, Rng rng) : params_(params), rng_(rng) {
  ValidateParams("barometer", params);
  drift_step_pa_ = params.bias_rw_density / std::sqrt(params.rate_hz);
}

msgs::BaroSample Barometer::Sample(const Truth& truth) {
  drift_pa_ += drift_step_pa_ * rng_.Normal();
  const double noise = params_.noise_sigma_pa * rng_.Normal();
  const double p = IsaPressure(params_.ground_altitude_m + truth.p_WB.z()) + bias_pa() + noise;

  msgs::BaroSample sample;
  sample.t_sample = truth.t;
  // Round half away from zero to whole Pa, clamped into the UInt32 range (NaN reads 0).
  constexpr double kMax = static_cast<double>(std::numeric_limits<std::uint32_t>::max());
  const double rounded = std::round(p);
  sample.pressure_pa = !(rounded > 0.0)  ? 0u
                       : rounded >= kMax ? std::numeric_limits<std::uint32_t>::max()
                                         : static_cast<std::uint32_t>(rounded);
  return sample;
}

}  // namespace boomerang::physics

#include "physics/sensors/imu.h"

#include <algorithm>
#include <cmath>

namespace boomerang::physics {

namespace {

Eigen::Vector3d NormalVector(Rng& rng, double sigma) {
  // Three separate statements: the draw order is part of the determinism contract.
  const double x = rng.Normal();
  const double y = rng.Normal();
  const double z = rng.Normal();
  return sigma * Eigen::Vector3d(x, y, z);
}

Eigen::Vector3d Clip(const Eigen::Vector3d& v, double range) {
  if (range <= 0.0) return v;
  return v.cwiseMax(-range).cwiseMin(range);
}

// Bit i: |v_i| reached the full scale (the reading was clipped to it).
std::uint8_t ClippedAxes(const Eigen::Vector3d& v, double range) {
  if (range <= 0.0) return 0;
  std::uint8_t bits = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(v[i]) >= range) bits = static_cast<std::uint8_t>(bits | (1u << i));
  }
  return bits;
}

}  // namespace

Imu::Imu(const ImuParams& params, Rng rng) : params_(params), rng_(rng) {
  ValidateParams("imu", params);

  // A white process of density N sampled at rate f has per-sample sigma N·√f; a random
  // walk of density K advances by K·√(1/f) per sample.
  const double sqrt_rate = std::sqrt(params.rate_hz);
  accel_sigma_ = params.accel_noise_density * sqrt_rate;
  gyro_sigma_ = params.gyro_noise_density * sqrt_rate;
  accel_bias_step_ = params.accel_bias_rw_density / sqrt_rate;
  gyro_bias_step_ = params.gyro_bias_rw_density / sqrt_rate;

  accel_bias_ = NormalVector(rng_, params.accel_bias_initial_sigma);
  gyro_bias_ = NormalVector(rng_, params.gyro_bias_initial_sigma);
}

msgs::ImuSample Imu::Sample(const Truth& truth) {
  accel_bias_ += NormalVector(rng_, accel_bias_step_);
  gyro_bias_ += NormalVector(rng_, gyro_bias_step_);
  const Eigen::Vector3d accel_noise = NormalVector(rng_, accel_sigma_);
  const Eigen::Vector3d gyro_noise = NormalVector(rng_, gyro_sigma_);

  msgs::ImuSample sample;
  sample.t_sample = truth.t;
  const Eigen::Vector3d specific_force = truth.specific_force_B + accel_bias_ + accel_noise;
  sample.specific_force_B = Clip(specific_force, params_.accel_range);
  sample.accel_clipped = ClippedAxes(specific_force, params_.accel_range);
  sample.w_WB_B = Clip(truth.w_WB_B + gyro_bias_ + gyro_noise, params_.gyro_range);
  return sample;
}

}  // namespace boomerang::physics

#include "physics/sensors/magnetometer.h"

#include <cmath>
#include <stdexcept>

namespace boomerang::physics {

namespace {
constexpr double kDegToRad = 0.017453292519943295;
}  // namespace

Magnetometer::Magnetometer(const MagnetometerParams& params, Rng rng) : params_(params), rng_(rng) {
  ValidateParams("magnetometer", params);
  field_W_ = FieldInWorld(params);
}

Eigen::Vector3d Magnetometer::FieldInWorld(const MagnetometerParams& params) {
  const double d = params.declination_deg * kDegToRad;
  const double i = params.inclination_deg * kDegToRad;
  const double f = params.field_intensity_T;
  return f * Eigen::Vector3d(std::cos(i) * std::sin(d), std::cos(i) * std::cos(d), -std::sin(i));
}

msgs::MagSample Magnetometer::Sample(const Truth& truth) {
  const double nx = rng_.Normal();
  const double ny = rng_.Normal();
  const double nz = rng_.Normal();
  msgs::MagSample sample;
  sample.t_sample = truth.t;
  sample.field_B = truth.q_WB.toRotationMatrix().transpose() * field_W_ + params_.hard_iron_bias_T +
                   params_.noise_sigma_T * Eigen::Vector3d(nx, ny, nz);
  return sample;
}

}  // namespace boomerang::physics

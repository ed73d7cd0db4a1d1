#pragma once
// Three-axis magnetometer: Earth's field (a constant vector in the world frame, set by
// intensity, declination and inclination) rotated into the body, plus a constant
// hard-iron offset and white noise.
#include <Eigen/Core>

#include "physics/truth.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

// Defaults: the field at Eugene, Oregon (44.05 N, 123.07 W, 130 m) from the World Magnetic
// Model WMM-2025 at epoch 2025.5 (D = 14.37° E, I = 65.94°, F = 50 820 nT), sensed by a
// Honeywell HMC5883L-class part.
struct MagnetometerParams {
  // Sample rate, Hz. (0, physics rate]; must divide the physics rate. The HMC5883L reaches
  // 160 Hz in single-measurement mode, the IST8310 200 Hz.
  double rate_hz = 100.0;
  // Total field intensity F, tesla. (0, 1e-4]; Earth's field is 22-67 µT.
  double field_intensity_T = 50.82e-6;
  // Declination D, degrees east of true north. [-180, 180].
  double declination_deg = 14.37;
  // Inclination I, degrees below the horizon (positive in the northern hemisphere). [-90, 90].
  double inclination_deg = 65.94;
  // White noise, 1-sigma per axis per sample, tesla. >= 0. HMC5883L noise floor: 2 mG = 0.2 µT.
  double noise_sigma_T = 0.2e-6;
  // Constant hard-iron offset in the body frame, tesla (any value). Zero: a calibrated
  // compass. A residual of ~1 µT is typical after calibration next to motor wiring.
  Eigen::Vector3d hard_iron_bias_T = Eigen::Vector3d::Zero();

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
    a->Visit("field_intensity_T", field_intensity_T, "T", Range::Above(0, 1e-4));
    a->Visit("declination_deg", declination_deg, "deg", Range::Between(-180, 180));
    a->Visit("inclination_deg", inclination_deg, "deg", Range::Between(-90, 90));
    a->Visit("noise_sigma_T", noise_sigma_T, "T", Range::NonNegative());
    a->Visit("hard_iron_bias_T", hard_iron_bias_T, "T", Range::Any());
  }
};

class Magnetometer {
 public:
  // Throws std::invalid_argument for a field out of range.
  Magnetometer(const MagnetometerParams& params, Rng rng);

  // One sample: R_WB^T · B_W + hard iron + noise. Reads three normals (x, y, z) per sample.
  msgs::MagSample Sample(const Truth& truth);

  // Earth's field in world ENU: F·(cos I·sin D, cos I·cos D, −sin I).
  static Eigen::Vector3d FieldInWorld(const MagnetometerParams& params);
  const Eigen::Vector3d& field_W() const { return field_W_; }
  const MagnetometerParams& params() const { return params_; }

 private:
  MagnetometerParams params_;
  Rng rng_;
  Eigen::Vector3d field_W_ = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::physics

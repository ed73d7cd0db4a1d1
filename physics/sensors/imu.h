#pragma once
// Six-axis MEMS IMU: accelerometer and gyroscope, each with white noise, a bias that
// starts at a random offset and then random-walks, and an optional saturation range.
#include <Eigen/Core>

#include "physics/truth.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

// Defaults: an InvenSense MPU-6000 (the flight-controller IMU of the Pixhawk/APM era),
// configured as PX4 configures it (±16 g, ±2000 °/s). Densities are per axis.
struct ImuParams {
  // Sample rate, Hz. (0, physics rate]; must divide the physics rate (the rig checks).
  double rate_hz = 1000.0;

  // Accelerometer white-noise density, m/s^2/√Hz. >= 0. Datasheet: 400 µg/√Hz.
  double accel_noise_density = 400e-6 * 9.80665;
  // Accelerometer bias random-walk density, m/s^3/√Hz (= m/s^2 per √s). >= 0. The datasheet
  // gives none; 4e-4 drifts about 1 mg in 10 min, what a 3 °C warm-up does at its ±0.35 mg/°C.
  double accel_bias_rw_density = 4e-4;
  // Accelerometer turn-on bias, 1-sigma per axis, m/s^2. >= 0. The residual after a level
  // calibration (~5 mg); the uncalibrated part is ±50 mg (x, y) and ±80 mg (z).
  double accel_bias_initial_sigma = 0.05;
  // Accelerometer full scale, m/s^2: readings clip to ±this. >= 0; 0 means no clipping.
  double accel_range = 16.0 * 9.80665;

  // Gyroscope white-noise density, rad/s/√Hz. >= 0. Datasheet: 0.005 °/s/√Hz.
  double gyro_noise_density = 0.005 * 0.017453292519943295;
  // Gyroscope bias random-walk density, rad/s^2/√Hz (= rad/s per √s). >= 0. The datasheet
  // gives none; measured MPU-6050 bias instability is ~0.0012 °/s (4 °/h). 1e-5 reaches that
  // within seconds and drifts 0.014 °/s in 10 min: deliberately inflated (Kalibr's advice)
  // to cover thermal drift.
  double gyro_bias_rw_density = 1e-5;
  // Gyroscope turn-on bias, 1-sigma per axis, rad/s. >= 0. The residual of the at-rest gyro
  // calibration autopilots run at boot (0.1 °/s); uncalibrated the datasheet allows ±20 °/s.
  double gyro_bias_initial_sigma = 0.1 * 0.017453292519943295;
  // Gyroscope full scale, rad/s: readings clip to ±this. >= 0; 0 means no clipping.
  double gyro_range = 2000.0 * 0.017453292519943295;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
    a->Visit("accel_noise_density", accel_noise_density, "m/s^2/sqrt(Hz)", Range::NonNegative());
    a->Visit("accel_bias_rw_density", accel_bias_rw_density, "m/s^3/sqrt(Hz)", Range::NonNegative());
    a->Visit("accel_bias_initial_sigma", accel_bias_initial_sigma, "m/s^2", Range::NonNegative());
    a->Visit("accel_range", accel_range, "m/s^2", Range::NonNegative());
    a->Visit("gyro_noise_density", gyro_noise_density, "rad/s/sqrt(Hz)", Range::NonNegative());
    a->Visit("gyro_bias_rw_density", gyro_bias_rw_density, "rad/s^2/sqrt(Hz)", Range::NonNegative());
    a->Visit("gyro_bias_initial_sigma", gyro_bias_initial_sigma, "rad/s", Range::NonNegative());
    a->Visit("gyro_range", gyro_range, "rad/s", Range::NonNegative());
  }
};

class Imu {
 public:
  // Throws std::invalid_argument for a field out of range. Draws the turn-on biases
  // (accel x, y, z, then gyro x, y, z) from `rng`.
  Imu(const ImuParams& params, Rng rng);

  // One sample; call once per 1/rate_hz of sim time. Per sample the stream is read in a
  // fixed order: accel bias steps x, y, z; gyro bias steps; accel noise; gyro noise.
  // The biases step first, so accel_bias()/gyro_bias() are the ones in the sample returned.
  msgs::ImuSample Sample(const Truth& truth);

  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }  // m/s^2
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }    // rad/s
  const ImuParams& params() const { return params_; }
  // Per-sample white-noise sigma: density * √rate.
  double accel_noise_sigma() const { return accel_sigma_; }
  double gyro_noise_sigma() const { return gyro_sigma_; }

 private:
  ImuParams params_;
  Rng rng_;
  double accel_sigma_ = 0.0;      // per-sample white noise, m/s^2
  double gyro_sigma_ = 0.0;       // rad/s
  double accel_bias_step_ = 0.0;  // per-sample bias random-walk step, m/s^2
  double gyro_bias_step_ = 0.0;   // rad/s
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::physics

#pragma once
// Test-only synthetic sensors: a known kinematic trajectory sampled by noisy IMU, mag,
// baro and GPS models. Noise comes from named boomerang::Rng streams, so a run is
// reproducible bit for bit.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

#include "rig/base/msgs/sensors.h"
#include "rig/base/rng.h"

namespace boomerang::nav::test {

struct TruthSample {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
};
using Trajectory = std::function<TruthSample(double t_s)>;

// At rest at p_W with attitude from ZYX angles.
Trajectory StaticTrajectory(const Eigen::Vector3d& p_W, double roll, double pitch, double yaw);
// At rest at the circle's start for rest_s, then the angular speed ramps up over ramp_s to
// omega; the vehicle stays level and faces along its velocity.
Trajectory CircleTrajectory(const Eigen::Vector3d& center_W, double radius_m, double omega_radps, double rest_s,
                            double ramp_s);

Eigen::Quaterniond FromEuler(double roll, double pitch, double yaw);

struct SensorSimParams {
  double gravity_mps2 = 9.80665;
  double accel_noise_density = 0.01;   // m/s^2/sqrt(Hz)
  double gyro_noise_density = 5.0e-4;  // rad/s/sqrt(Hz)
  double imu_rate_hz = 1000.0;
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  double mag_declination_rad = 0.0;
  double mag_inclination_rad = 0.0;
  double mag_strength_t = 50e-6;
  double mag_noise_t = 0.5e-6;
  double ground_pressure_pa = 97000.0;  // at take-off (field elevation ~360 m)
  double baro_noise_pa = 2.0;
  double gps_horizontal_sigma_m = 1.5;
  double gps_vertical_sigma_m = 3.0;
  double gps_velocity_sigma_mps = 0.2;
};

class SensorSim {
 public:
  SensorSim(Trajectory trajectory, const SensorSimParams& params, std::uint64_t seed);

  TruthSample Truth(msgs::TimeNs t) const { return trajectory_(msgs::ToSeconds(t)); }
  msgs::ImuSample Imu(msgs::TimeNs t);
  msgs::MagSample Mag(msgs::TimeNs t);
  msgs::BaroSample Baro(msgs::TimeNs t);
  // The fix describes the vehicle at t_sample (the caller delivers it later for latency).
  msgs::GpsFix Gps(msgs::TimeNs t_sample);
  // Height above take-off with Gaussian noise (for tests that skip the pressure path).
  double BaroHeight(msgs::TimeNs t, double sigma_m);

  Eigen::Vector3d MagField_W() const;
  const SensorSimParams& params() const { return params_; }

 private:
  Eigen::Vector3d Noise3(Rng& rng, double sigma);

  Trajectory trajectory_;
  SensorSimParams params_;
  Rng imu_rng_;
  Rng mag_rng_;
  Rng baro_rng_;
  Rng gps_rng_;
  double z_takeoff_;
};

}  // namespace boomerang::nav::test

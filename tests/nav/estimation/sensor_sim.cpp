#include "tests/nav/estimation/sensor_sim.h"

#include <cmath>

#include "nav/estimation/isa.h"

namespace boomerang::nav::test {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Eigen::Quaterniond FromEuler(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Trajectory StaticTrajectory(const Eigen::Vector3d& p_W, double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q = FromEuler(roll, pitch, yaw);
  return [p_W, q](double) {
    TruthSample s;
    s.p_W = p_W;
    s.q_WB = q;
    return s;
  };
}

Trajectory CircleTrajectory(const Eigen::Vector3d& center_W, double radius_m, double omega_radps, double rest_s,
                            double ramp_s) {
  return [=](double t) {
    // Phase theta(t): 0 at rest, constant angular acceleration over the ramp, then omega.
    const double alpha = omega_radps / ramp_s;
    double theta = 0.0, theta_dot = 0.0, theta_ddot = 0.0;
    if (t > rest_s + ramp_s) {
      theta = 0.5 * alpha * ramp_s * ramp_s + omega_radps * (t - rest_s - ramp_s);
      theta_dot = omega_radps;
    } else if (t > rest_s) {
      const double tau = t - rest_s;
      theta = 0.5 * alpha * tau * tau;
      theta_dot = alpha * tau;
      theta_ddot = alpha;
    }
    const double c = std::cos(theta), s = std::sin(theta);
    TruthSample out;
    out.p_W = center_W + radius_m * Eigen::Vector3d(c, s, 0.0);
    out.v_W = radius_m * theta_dot * Eigen::Vector3d(-s, c, 0.0);
    out.a_W = radius_m * theta_ddot * Eigen::Vector3d(-s, c, 0.0) -
              radius_m * theta_dot * theta_dot * Eigen::Vector3d(c, s, 0.0);
    out.q_WB = FromEuler(0.0, 0.0, theta + 0.5 * kPi);
    out.w_WB_B = Eigen::Vector3d(0.0, 0.0, theta_dot);
    return out;
  };
}

SensorSim::SensorSim(Trajectory trajectory, const SensorSimParams& params, std::uint64_t seed)
    : trajectory_(std::move(trajectory)),
      params_(params),
      imu_rng_(Rng::Stream(seed, "imu")),
      mag_rng_(Rng::Stream(seed, "mag")),
      baro_rng_(Rng::Stream(seed, "baro")),
      gps_rng_(Rng::Stream(seed, "gps")) {
  z_takeoff_ = trajectory_(0.0).p_W.z();
}

Eigen::Vector3d SensorSim::Noise3(Rng& rng, double sigma) {
  const double x = rng.Normal(0.0, sigma);
  const double y = rng.Normal(0.0, sigma);
  const double z = rng.Normal(0.0, sigma);
  return Eigen::Vector3d(x, y, z);
}

Eigen::Vector3d SensorSim::MagField_W() const {
  const double d = params_.mag_declination_rad, i = params_.mag_inclination_rad;
  return params_.mag_strength_t * Eigen::Vector3d(std::cos(i) * std::sin(d), std::cos(i) * std::cos(d), -std::sin(i));
}

msgs::ImuSample SensorSim::Imu(msgs::TimeNs t) {
  const TruthSample s = Truth(t);
  const double root_rate = std::sqrt(params_.imu_rate_hz);
  msgs::ImuSample imu;
  imu.t_sample = t;
  const Eigen::Vector3d g_W(0.0, 0.0, -params_.gravity_mps2);
  imu.specific_force_B = s.q_WB.conjugate() * (s.a_W - g_W) + params_.accel_bias +
                         Noise3(imu_rng_, params_.accel_noise_density * root_rate);
  imu.w_WB_B = s.w_WB_B + params_.gyro_bias + Noise3(imu_rng_, params_.gyro_noise_density * root_rate);
  return imu;
}

msgs::MagSample SensorSim::Mag(msgs::TimeNs t) {
  const TruthSample s = Truth(t);
  msgs::MagSample m;
  m.t_sample = t;
  m.field_B = s.q_WB.conjugate() * MagField_W() + Noise3(mag_rng_, params_.mag_noise_t);
  return m;
}

msgs::BaroSample SensorSim::Baro(msgs::TimeNs t) {
  const double h = Truth(t).p_W.z() - z_takeoff_;
  const double field_alt = isa::AltitudeFromPressure(params_.ground_pressure_pa);
  const double p = isa::PressureFromAltitude(field_alt + h) + baro_rng_.Normal(0.0, params_.baro_noise_pa);
  msgs::BaroSample b;
  b.t_sample = t;
  b.pressure_pa = static_cast<std::uint32_t>(std::lround(p));
  return b;
}

double SensorSim::BaroHeight(msgs::TimeNs t, double sigma_m) {
  return Truth(t).p_W.z() + baro_rng_.Normal(0.0, sigma_m);
}

msgs::GpsFix SensorSim::Gps(msgs::TimeNs t_sample) {
  const TruthSample s = Truth(t_sample);
  msgs::GpsFix f;
  f.t_sample = t_sample;
  f.has_fix = true;
  const double sh = params_.gps_horizontal_sigma_m, sv = params_.gps_vertical_sigma_m;
  const double ex = gps_rng_.Normal(0.0, sh);
  const double ey = gps_rng_.Normal(0.0, sh);
  const double ez = gps_rng_.Normal(0.0, sv);
  f.p_W = s.p_W + Eigen::Vector3d(ex, ey, ez);
  f.v_W = s.v_W + Noise3(gps_rng_, params_.gps_velocity_sigma_mps);
  f.horizontal_accuracy_m = sh;
  f.vertical_accuracy_m = sv;
  f.satellites = 12;
  return f;
}

}  // namespace boomerang::nav::test

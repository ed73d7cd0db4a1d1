#pragma once
// The error-state Kalman filter's noise, gates and initial uncertainties (nav/estimation/eskf.h).
#include "rig/base/params.h"

namespace boomerang::nav {

struct EskfParams {
  // --- IMU noise (continuous-time densities; the discrete variance is density^2 * dt).
  double accel_noise_density = 0.01;       // m/s^2/sqrt(Hz): accelerometer white noise (inflate for vibration)
  double gyro_noise_density = 5.0e-4;      // rad/s/sqrt(Hz): gyroscope white noise
  double accel_bias_random_walk = 1.0e-3;  // m/s^3/sqrt(Hz): accelerometer bias drift
  double gyro_bias_random_walk = 1.0e-5;   // rad/s^2/sqrt(Hz): gyroscope bias drift
  double baro_bias_random_walk = 0.01;     // m/s/sqrt(Hz): barometer drift (weather, temperature)
  // A clipped accelerometer axis (ImuSample::accel_clipped) hides a velocity change of
  // unknown size: this 1-sigma, m/s, is added along that body axis for the step.
  // A 2 m/s touchdown stops in one physics tick, about 190 g against a 16 g full scale.
  double accel_clip_velocity_sigma_mps = 2.0;

  // --- Initial 1-sigma uncertainties.
  double initial_position_sigma_m = 1.0;    // horizontal, when no position is given
  double initial_height_sigma_m = 0.1;      // vertical (z = height above take-off is known)
  double initial_velocity_sigma_mps = 0.1;  // at rest
  double initial_tilt_sigma_rad = 0.02;     // roll/pitch from the accelerometer
  double initial_yaw_sigma_rad = 0.1;       // heading from the magnetometer
  double initial_accel_bias_sigma_mps2 = 0.1;
  double initial_gyro_bias_sigma_radps = 0.01;
  double initial_baro_bias_sigma_m = 0.5;
  bool init_gyro_bias_from_rest = true;  // the averaged at-rest gyro is the initial gyro bias
  double init_accel_sigma_mps2 = 0.02;   // noise of the averaged at-rest specific force; levelling
                                         // ties tilt to the accel bias with this sigma (see docs)

  // --- Environment.
  double gravity_mps2 = 9.80665;  // magnitude; W is ENU, gravity is -z
  // Earth's field direction where the vehicle flies (the rig hands it over from the scenario).
  double mag_declination_rad = 0.0;  // magnetic north east of true north, positive east
  double mag_inclination_rad = 0.0;  // dip below the horizontal, positive down

  // --- GPS.
  double gps_horizontal_sigma_m = 1.5;  // used when a fix reports no accuracy (<= 0)
  double gps_vertical_sigma_m = 3.0;    // likewise
  double gps_min_sigma_m = 0.1;         // floor on the reported accuracies
  double gps_velocity_sigma_mps = 0.1;  // GpsFix has no velocity accuracy; twice an M8's 0.05 m/s
  // Most of a GNSS position error is slow (atmosphere, orbits, multipath): a horizontal
  // random-walk state b_gps takes it, z_h = p_h + b_gps + white. b_gps is 0 at
  // initialisation, so the filter's frame is the GPS's frame at take-off (the frame of
  // home and of the map) and only the GPS's wander since then is estimated; the IMU and
  // the GPS velocity, which has no such error, tell the wander from real motion.
  // The reported horizontal accuracy is split in the receiver class's proportions: its
  // white part is accuracy * w / hypot(w, b), w = gps_white_sigma_m, b = gps_bias_sigma_m
  // (a fixed b subtracted from it would leave almost nothing white for a receiver that
  // reports better than b, and every fix would fail the gate). b = 0 turns the state
  // off: the whole reported accuracy is then white.
  double gps_bias_sigma_m = 2.0;            // m per axis, stationary 1-sigma of the slow part
  double gps_white_sigma_m = 0.7;           // m per axis, the white part beside it
  double gps_bias_time_constant_s = 600.0;  // its correlation time; the state's random walk
                                            // is sigma * sqrt(2 / tau) per sqrt(s)
  // Fuse GPS z (the caller makes it height above take-off). Off by default, as in PX4's
  // EKF2: the barometer is the height source, and GNSS height wanders by metres over
  // minutes, which the filter would otherwise take as a real climb (measured: a 10 m
  // hover sank 1.2 m in 30 s with it on).
  bool gps_use_vertical = false;
  double gps_position_gate_chi2 = 13.82;  // Mahalanobis^2 gate, 99.9 %: 13.82 for 2 dof (no z), 16.27 for 3
  double gps_velocity_gate_chi2 = 16.27;  // Mahalanobis^2 gate, 3 dof; 99.9 %
  int gps_reset_after_rejections = 10;    // after this many position rejections in a row,
                                          // reset position/velocity to the fix (0 = never)

  // --- Barometer (height above take-off; the bias state absorbs drift).
  double baro_sigma_m = 0.3;                   // white noise of one baro height sample
  double baro_gate_chi2 = 10.83;               // 1 dof, 99.9 %
  int baro_reset_after_rejections = 25;        // after this many rejections in a row (0.5 s at
                                               // 50 Hz), reset the height to the barometer (0 = never)
  double baro_reset_velocity_sigma_mps = 1.0;  // vertical-velocity 1-sigma after such a reset

  // --- Magnetometer (heading only, see UpdateMag).
  double mag_heading_sigma_rad = 0.05;         // heading noise incl. local disturbances
  double mag_gate_chi2 = 10.83;                // 1 dof, 99.9 %
  double mag_inclination_tolerance_rad = 0.0;  // reject a sample whose measured dip differs
                                               // from mag_inclination_rad by more (0 = off)

  // --- Visual fixes (map localisation, visual odometry).
  double position2d_gate_chi2 = 13.82;  // 2 dof, 99.9 %
  double yaw_gate_chi2 = 10.83;         // 1 dof, 99.9 %
  double velocity2d_gate_chi2 = 13.82;  // 2 dof, 99.9 %

  // --- Bookkeeping.
  double history_period_s = 0.005;      // spacing of the state history for delayed
                                        // measurements; 256 entries, so 1.28 s at the default
  double max_measurement_age_s = 1.0;   // older measurements are skipped; keep <= 256 * history_period_s
  double position_valid_sigma_m = 5.0;  // NavEstimate::position_valid while the horizontal 1-sigma is below

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("accel_noise_density", accel_noise_density, "m/s^2/sqrt(Hz)", Range::Positive());
    a->Visit("gyro_noise_density", gyro_noise_density, "rad/s/sqrt(Hz)", Range::Positive());
    a->Visit("accel_bias_random_walk", accel_bias_random_walk, "m/s^3/sqrt(Hz)", Range::NonNegative());
    a->Visit("gyro_bias_random_walk", gyro_bias_random_walk, "rad/s^2/sqrt(Hz)", Range::NonNegative());
    a->Visit("baro_bias_random_walk", baro_bias_random_walk, "m/s/sqrt(Hz)", Range::NonNegative());
    a->Visit("accel_clip_velocity_sigma_mps", accel_clip_velocity_sigma_mps, "m/s", Range::NonNegative());
    a->Visit("initial_position_sigma_m", initial_position_sigma_m, "m", Range::Positive());
    a->Visit("initial_height_sigma_m", initial_height_sigma_m, "m", Range::Positive());
    a->Visit("initial_velocity_sigma_mps", initial_velocity_sigma_mps, "m/s", Range::Positive());
    a->Visit("initial_tilt_sigma_rad", initial_tilt_sigma_rad, "rad", Range::Positive());
    a->Visit("initial_yaw_sigma_rad", initial_yaw_sigma_rad, "rad", Range::Positive());
    a->Visit("initial_accel_bias_sigma_mps2", initial_accel_bias_sigma_mps2, "m/s^2", Range::Positive());
    a->Visit("initial_gyro_bias_sigma_radps", initial_gyro_bias_sigma_radps, "rad/s", Range::Positive());
    a->Visit("initial_baro_bias_sigma_m", initial_baro_bias_sigma_m, "m", Range::Positive());
    a->Visit("init_gyro_bias_from_rest", init_gyro_bias_from_rest);
    a->Visit("init_accel_sigma_mps2", init_accel_sigma_mps2, "m/s^2", Range::Positive());
    a->Derived("gravity_mps2", gravity_mps2, "m/s^2", Range::Positive(), "environment.gravity_mps2");
    a->Derived("mag_declination_rad", mag_declination_rad, "rad", Range::Between(-3.141592653589793, 3.141592653589793),
               "sensors.magnetometer.declination_deg");
    a->Derived("mag_inclination_rad", mag_inclination_rad, "rad",
               Range::Between(-1.5707963267948966, 1.5707963267948966), "sensors.magnetometer.inclination_deg");
    a->Visit("gps_horizontal_sigma_m", gps_horizontal_sigma_m, "m", Range::Positive());
    a->Visit("gps_vertical_sigma_m", gps_vertical_sigma_m, "m", Range::Positive());
    a->Visit("gps_min_sigma_m", gps_min_sigma_m, "m", Range::Positive());
    a->Visit("gps_velocity_sigma_mps", gps_velocity_sigma_mps, "m/s", Range::Positive());
    a->Visit("gps_bias_sigma_m", gps_bias_sigma_m, "m", Range::NonNegative());
    a->Visit("gps_white_sigma_m", gps_white_sigma_m, "m", Range::Positive());
    a->Visit("gps_bias_time_constant_s", gps_bias_time_constant_s, "s", Range::Positive());
    a->Visit("gps_use_vertical", gps_use_vertical);
    a->Visit("gps_position_gate_chi2", gps_position_gate_chi2, "", Range::Positive());
    a->Visit("gps_velocity_gate_chi2", gps_velocity_gate_chi2, "", Range::Positive());
    a->Visit("gps_reset_after_rejections", gps_reset_after_rejections, "", Range::NonNegative());
    a->Visit("baro_sigma_m", baro_sigma_m, "m", Range::Positive());
    a->Visit("baro_gate_chi2", baro_gate_chi2, "", Range::Positive());
    a->Visit("baro_reset_after_rejections", baro_reset_after_rejections, "", Range::NonNegative());
    a->Visit("baro_reset_velocity_sigma_mps", baro_reset_velocity_sigma_mps, "m/s", Range::Positive());
    a->Visit("mag_heading_sigma_rad", mag_heading_sigma_rad, "rad", Range::Positive());
    a->Visit("mag_gate_chi2", mag_gate_chi2, "", Range::Positive());
    a->Visit("mag_inclination_tolerance_rad", mag_inclination_tolerance_rad, "rad", Range::NonNegative());
    a->Visit("position2d_gate_chi2", position2d_gate_chi2, "", Range::Positive());
    a->Visit("yaw_gate_chi2", yaw_gate_chi2, "", Range::Positive());
    a->Visit("velocity2d_gate_chi2", velocity2d_gate_chi2, "", Range::Positive());
    a->Visit("history_period_s", history_period_s, "s", Range::Between(1e-4, 0.1));
    a->Visit("max_measurement_age_s", max_measurement_age_s, "s", Range::Positive());
    a->Visit("position_valid_sigma_m", position_valid_sigma_m, "m", Range::Positive());
  }
};

}  // namespace boomerang::nav

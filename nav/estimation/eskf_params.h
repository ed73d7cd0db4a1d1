#pragma once
// The error-state Kalman filter's noise, gates and initial uncertainties (nav/estimation/eskf.h).

namespace boomerang::nav {

struct EskfParams {
  // --- IMU noise (continuous-time densities; the discrete variance is density^2 * dt).
  double accel_noise_density = 0.01;         // m/s^2/sqrt(Hz), > 0: accelerometer white noise (inflate for vibration)
  double gyro_noise_density = 5.0e-4;        // rad/s/sqrt(Hz), > 0: gyroscope white noise
  double accel_bias_random_walk = 1.0e-3;    // m/s^3/sqrt(Hz), >= 0: accelerometer bias drift
  double gyro_bias_random_walk = 1.0e-5;     // rad/s^2/sqrt(Hz), >= 0: gyroscope bias drift
  double baro_bias_random_walk = 0.01;       // m/s/sqrt(Hz), >= 0: barometer drift (weather, temperature)
  // A clipped accelerometer axis (ImuSample::accel_clipped) hides a velocity change of
  // unknown size: this 1-sigma, m/s, >= 0, is added along that body axis for the step.
  // A 2 m/s touchdown stops in one physics tick, about 190 g against a 16 g full scale.
  double accel_clip_velocity_sigma_mps = 2.0;

  // --- Initial 1-sigma uncertainties.
  double initial_position_sigma_m = 1.0;          // > 0: horizontal, when no position is given
  double initial_height_sigma_m = 0.1;            // > 0: vertical (z = height above take-off is known)
  double initial_velocity_sigma_mps = 0.1;        // > 0: at rest
  double initial_tilt_sigma_rad = 0.02;           // > 0: roll/pitch from the accelerometer
  double initial_yaw_sigma_rad = 0.1;             // > 0: heading from the magnetometer
  double initial_accel_bias_sigma_mps2 = 0.1;     // > 0
  double initial_gyro_bias_sigma_radps = 0.01;    // > 0
  double initial_baro_bias_sigma_m = 0.5;         // > 0
  bool init_gyro_bias_from_rest = true;           // the averaged at-rest gyro is the initial gyro bias
  double init_accel_sigma_mps2 = 0.02;            // > 0: noise of the averaged at-rest specific force; levelling
                                                  // ties tilt to the accel bias with this sigma (see docs)

  // --- Environment.
  double gravity_mps2 = 9.80665;                  // > 0: magnitude; W is ENU, gravity is -z
  // Earth's field direction where the vehicle flies (the rig hands it over from the scenario).
  double mag_declination_rad = 0.0;               // [-pi, pi]: magnetic north east of true north, positive east
  double mag_inclination_rad = 0.0;               // [-pi/2, pi/2]: dip below the horizontal, positive down

  // --- GPS.
  double gps_horizontal_sigma_m = 1.5;    // > 0: used when a fix reports no accuracy (<= 0)
  double gps_vertical_sigma_m = 3.0;      // > 0: likewise
  double gps_min_sigma_m = 0.1;           // > 0: floor on the reported accuracies
  double gps_velocity_sigma_mps = 0.1;    // > 0: GpsFix has no velocity accuracy; twice an M8's 0.05 m/s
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
  double gps_bias_sigma_m = 2.0;          // >= 0: m per axis, stationary 1-sigma of the slow part
  double gps_white_sigma_m = 0.7;         // > 0: m per axis, the white part beside it
  double gps_bias_time_constant_s = 600.0;  // > 0: its correlation time; the state's random walk
                                            // is sigma * sqrt(2 / tau) per sqrt(s)
  // Fuse GPS z (the caller makes it height above take-off). Off by default, as in PX4's
  // EKF2: the barometer is the height source, and GNSS height wanders by metres over
  // minutes, which the filter would otherwise take as a real climb (measured: a 10 m
  // hover sank 1.2 m in 30 s with it on).
  bool gps_use_vertical = false;
  double gps_position_gate_chi2 = 13.82;  // > 0: Mahalanobis^2 gate, 99.9 %: 13.82 for 2 dof (no z), 16.27 for 3
  double gps_velocity_gate_chi2 = 16.27;  // > 0: Mahalanobis^2 gate, 3 dof; 99.9 %
  int gps_reset_after_rejections = 10;    // >= 0: after this many position rejections in a row,
                                          // reset position/velocity to the fix (0 = never)

  // --- Barometer (height above take-off; the bias state absorbs drift).
  double baro_sigma_m = 0.3;              // > 0: white noise of one baro height sample
  double baro_gate_chi2 = 10.83;          // > 0: 1 dof, 99.9 %
  int baro_reset_after_rejections = 25;   // >= 0: after this many rejections in a row (0.5 s at
                                          // 50 Hz), reset the height to the barometer (0 = never)
  double baro_reset_velocity_sigma_mps = 1.0;  // > 0: vertical-velocity 1-sigma after such a reset

  // --- Magnetometer (heading only, see UpdateMag).
  double mag_heading_sigma_rad = 0.05;    // > 0: heading noise incl. local disturbances
  double mag_gate_chi2 = 10.83;           // > 0: 1 dof, 99.9 %
  double mag_inclination_tolerance_rad = 0.0;  // >= 0: reject a sample whose measured dip differs
                                               // from mag_inclination_rad by more (0 = off)

  // --- Visual fixes (map localisation, visual odometry).
  double position2d_gate_chi2 = 13.82;    // > 0: 2 dof, 99.9 %
  double yaw_gate_chi2 = 10.83;           // > 0: 1 dof, 99.9 %
  double velocity2d_gate_chi2 = 13.82;    // > 0: 2 dof, 99.9 %

  // --- Bookkeeping.
  double history_period_s = 0.005;        // (0, 0.1]: spacing of the state history for delayed
                                          // measurements; 256 entries, so 1.28 s at the default
  double max_measurement_age_s = 1.0;     // > 0: older measurements are skipped; keep <= 256 * history_period_s
  double position_valid_sigma_m = 5.0;    // > 0: NavEstimate::position_valid while the horizontal 1-sigma is below
};

}  // namespace boomerang::nav

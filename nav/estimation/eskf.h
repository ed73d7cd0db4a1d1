#pragma once
// Error-state Kalman filter for IMU-driven navigation (J. Solà, "Quaternion kinematics
// for the error-state Kalman filter", 2017, sections 5 and 6; local (body-frame)
// attitude error). The nominal state integrates the IMU; an 18-dimensional error state
// carries the covariance:
//   dx = [dp_W(3) dv_W(3) dtheta_B(3) db_a(3) db_g(3) db_baro(1) db_gps(2)]
// Everything is fixed-size: Predict() and the updates never touch the heap.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "nav/estimation/state_history.h"
#include "rig/msgs/estimate.h"
#include "rig/msgs/sensors.h"
#include "rig/msgs/time.h"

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

enum class UpdateStatus : std::uint8_t {
  kAccepted = 0,  // fused
  kRejected = 1,  // failed the Mahalanobis gate, not fused (counted)
  kReset = 2,     // too many rejections in a row: the state was reset to the measurement
  kSkipped = 3,   // not initialised, invalid input (no fix, sigma <= 0), or too old
};
const char* ToString(UpdateStatus s);

struct GpsUpdateResult {
  UpdateStatus position = UpdateStatus::kSkipped;
  UpdateStatus velocity = UpdateStatus::kSkipped;
};

// Counters of what the filter did with its inputs, for metrics and tests.
struct EskfCounters {
  std::int64_t imu_predicted = 0;
  std::int64_t imu_dropped = 0;  // not newer than the previous sample
  std::int64_t gps_position_accepted = 0;
  std::int64_t gps_position_rejected = 0;
  std::int64_t gps_velocity_accepted = 0;
  std::int64_t gps_velocity_rejected = 0;
  std::int64_t gps_resets = 0;
  std::int64_t baro_accepted = 0;
  std::int64_t baro_rejected = 0;
  std::int64_t baro_resets = 0;
  std::int64_t accel_clipped_steps = 0;  // filter steps with a clipped accelerometer axis
  std::int64_t mag_accepted = 0;
  std::int64_t mag_rejected = 0;
  std::int64_t position2d_accepted = 0;
  std::int64_t position2d_rejected = 0;
  std::int64_t position2d_resets = 0;
  std::int64_t velocity2d_accepted = 0;
  std::int64_t velocity2d_rejected = 0;
  std::int64_t yaw_accepted = 0;
  std::int64_t yaw_rejected = 0;
  std::int64_t zero_velocity_updates = 0;
  std::int64_t too_old = 0;  // measurements skipped for age
};

// Throws std::invalid_argument "eskf.<field> is out of range" for a field outside the
// range its comment gives. The YAML binding checks first and names the file and line;
// this guards params built in code.
void ValidateEskfParams(const EskfParams& p);

class Eskf {
 public:
  static constexpr int kN = 18;  // error-state dimension
  // Offsets of the error-state blocks.
  static constexpr int kP = 0, kV = 3, kTheta = 6, kBa = 9, kBg = 12, kBaro = 15, kGpsBias = 16;
  using StateVector = Eigen::Matrix<double, kN, 1>;
  using Covariance = Eigen::Matrix<double, kN, kN>;

  explicit Eskf(const EskfParams& params = {});

  // Levels from the at-rest specific force, takes the heading from the tilt-compensated
  // field and the declination (a zero field gives yaw 0 with a pi sigma), the gyro bias
  // from the at-rest rate (init_gyro_bias_from_rest). The caller averages the samples
  // (Estimator does). Position p_W with per-axis sigmas; the first overload puts the
  // vehicle at the origin with the initial_position/height sigmas. Returns false (and
  // stays uninitialised) if the specific force is far from gravity.
  bool Initialize(const msgs::ImuSample& averaged_at_rest, const msgs::MagSample& mag, msgs::TimeNs t);
  bool Initialize(const msgs::ImuSample& averaged_at_rest, const msgs::MagSample& mag, msgs::TimeNs t,
                  const Eigen::Vector3d& p_W, const Eigen::Vector3d& position_sigma_m);

  // Propagates the nominal state and the covariance to imu.t_sample, using the mean of
  // the previous and this sample over the interval. A sample not newer than the
  // filter time is dropped (counted).
  void Predict(const msgs::ImuSample& imu);

  // Position (against p + b_gps) and velocity, each gated on its own. The fix is compared with the state at
  // its t_sample (from the history), the correction is applied now.
  GpsUpdateResult UpdateGps(const msgs::GpsFix& fix);
  // Height above take-off: z + baro bias.
  UpdateStatus UpdateBaroHeight(double height_m, double sigma_m, msgs::TimeNs t_sample);
  // Heading only: the field is rotated into W with the attitude at t_sample and its
  // azimuth compared with magnetic north's (declination). Only the world yaw and the gyro
  // bias about world up are corrected, so a disturbed field never tilts the attitude.
  UpdateStatus UpdateMag(const msgs::MagSample& mag);
  // A horizontal position fix (visual localisation), cov in m^2.
  UpdateStatus UpdatePosition2d(const Eigen::Vector2d& p_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample);
  // Sets the horizontal position to a fix taken at t_sample (carried forward with the
  // filter's motion since), forgetting the old one and its correlations: for a visual
  // fix the gate keeps refusing after a long stretch on dead reckoning, or after the nav
  // has caught the GPS lying.
  UpdateStatus ResetPosition2d(const Eigen::Vector2d& p_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample);
  // A horizontal velocity fix (visual odometry: the mean over an interval, stamped at its
  // middle), cov in (m/s)^2.
  UpdateStatus UpdateVelocity2d(const Eigen::Vector2d& v_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample);
  // A yaw fix (rad, ENU: x axis from east, counter-clockwise), at the filter time or at t_sample.
  UpdateStatus UpdateYaw(double yaw_rad, double sigma_rad);
  UpdateStatus UpdateYaw(double yaw_rad, double sigma_rad, msgs::TimeNs t_sample);
  // Zero-velocity pseudo-measurement: call while the vehicle is known to stand still.
  UpdateStatus UpdateZeroVelocity(double sigma_mps);

  msgs::NavEstimate Estimate() const;

  bool initialized() const { return initialized_; }
  msgs::TimeNs time() const { return t_; }
  const Eigen::Vector3d& p_W() const { return p_; }
  const Eigen::Vector3d& v_W() const { return v_; }
  const Eigen::Quaterniond& q_WB() const { return q_; }
  const Eigen::Vector3d& accel_bias() const { return b_a_; }
  const Eigen::Vector3d& gyro_bias() const { return b_g_; }
  double baro_bias() const { return b_baro_; }
  // The GPS's horizontal wander since initialisation, as estimated (east, north), m.
  const Eigen::Vector2d& gps_bias() const { return b_gps_; }
  // The white variance, m^2, of a fix's horizontal position: its reported accuracy's
  // white share (gps_horizontal_sigma_m when it reports none).
  double GpsWhiteVariance(double reported_accuracy_m) const;
  const Covariance& covariance() const { return P_; }
  const EskfCounters& counters() const { return counters_; }
  // GPS position fixes refused by the gate since the last one accepted.
  int gps_rejections_in_a_row() const { return gps_rejections_in_a_row_; }
  const EskfParams& params() const { return params_; }
  // 1-sigma of the horizontal position: sqrt of the larger eigenvalue of its 2x2 block.
  double HorizontalSigma() const;

 private:
  template <int M>
  UpdateStatus Correct(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kN>& H,
                       const Eigen::Matrix<double, M, M>& R, double gate_chi2, bool heading_only = false);
  void Inject(const StateVector& dx);
  void RecordHistory(bool force);
  bool StateAt(msgs::TimeNs t, KinematicState* s);
  UpdateStatus ResetToGps(const msgs::GpsFix& fix, const KinematicState& past, double var_h, double sigma_v);
  UpdateStatus ResetHeightToBaro(double innovation_m, double sigma_m);

  EskfParams params_;
  Eigen::Vector3d g_W_;
  Eigen::Vector3d mag_north_W_;  // unit horizontal direction of magnetic north

  bool initialized_ = false;
  msgs::TimeNs t_ = 0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d b_a_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_g_ = Eigen::Vector3d::Zero();
  double b_baro_ = 0.0;
  Eigen::Vector2d b_gps_ = Eigen::Vector2d::Zero();
  Covariance P_ = Covariance::Zero();

  msgs::ImuSample last_imu_;
  StateHistory history_;
  msgs::TimeNs history_period_ns_ = 0;
  int gps_rejections_in_a_row_ = 0;
  int baro_rejections_in_a_row_ = 0;
  EskfCounters counters_;
};

}  // namespace boomerang::nav

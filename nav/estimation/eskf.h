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

#include "nav/estimation/eskf_params.h"
#include "nav/estimation/state_history.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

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
  const msgs::FilterCounters& counters() const { return counters_; }
  // The normalised innovation squared (y^T S^-1 y) of the last update that reached the
  // gate, accepted or refused: the integrity monitor's consistency test.
  double last_nis() const { return last_nis_; }
  // GPS position fixes refused by the gate since the last one accepted.
  int gps_rejections_in_a_row() const { return gps_rejections_in_a_row_; }
  const EskfParams& params() const { return params_; }
  // 1-sigma of the horizontal position: sqrt of the larger eigenvalue of its 2x2 block.
  double HorizontalSigma() const;
  // The nominal kinematic state at time t, as the updates compare a delayed measurement
  // with it: from the history for a past t, extrapolated with the velocity for a t ahead
  // of the filter. False before initialisation or for a t older than max_measurement_age_s.
  bool KinematicStateAt(msgs::TimeNs t, KinematicState* s) const;

 private:
  template <int M>
  UpdateStatus Correct(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kN>& H,
                       const Eigen::Matrix<double, M, M>& R, double gate_chi2, bool heading_only = false);
  void Inject(const StateVector& dx);
  void RecordHistory(bool force);
  bool StateAt(msgs::TimeNs t, KinematicState* s);  // counts a measurement too old
  void LookUpState(msgs::TimeNs t, KinematicState* s) const;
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
  double last_nis_ = 0.0;

  msgs::ImuSample last_imu_;
  StateHistory history_;
  msgs::TimeNs history_period_ns_ = 0;
  int gps_rejections_in_a_row_ = 0;
  int baro_rejections_in_a_row_ = 0;
  msgs::FilterCounters counters_;
};

}  // namespace boomerang::nav

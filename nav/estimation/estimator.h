#pragma once
// The nav stack's state estimator: feed it every sensor message in time order. It
// collects an at-rest window to initialise the ESKF, forms the take-off pressure
// reference, re-references GPS height to the take-off point, and routes each message.
#include <Eigen/Core>
#include <cstdint>

#include "nav/estimation/baro_height.h"
#include "nav/estimation/eskf.h"
#include "nav/estimation/estimator_params.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/sensors.h"

namespace boomerang::nav {

class Estimator {
 public:
  explicit Estimator(const EstimatorParams& params = {});

  void OnImu(const msgs::ImuSample& imu);
  void OnMag(const msgs::MagSample& mag);
  void OnBaro(const msgs::BaroSample& baro);
  void OnGps(const msgs::GpsFix& fix);

  // While true (the mission knows the vehicle stands on the ground), zero-velocity
  // updates every zupt_period_s keep the estimate from drifting. Off by default.
  void SetStationary(bool stationary) { stationary_ = stationary; }
  // A sensor the integrity monitor found failing is left out of the filter until it
  // recovers (the sensor failsafe, docs/failsafes.md).
  void ExcludeMag(bool excluded) { mag_excluded_ = excluded; }
  void ExcludeBaro(bool excluded) { baro_excluded_ = excluded; }
  bool stationary() const { return stationary_; }
  // Off once the nav has caught the GPS lying (spoofing): its fixes are then ignored.
  void SetGpsTrusted(bool trusted) { gps_trusted_ = trusted; }
  bool gps_trusted() const { return gps_trusted_; }
  // The horizontal frame: the GPS's ENU once a fix has been fused (or started the
  // filter); until then the take-off point is the origin (the first picture's frame).
  bool frame_from_gps() const { return frame_from_gps_; }

  // Before initialisation: a default estimate at the latest message time, position_valid false.
  msgs::NavEstimate Estimate() const;
  bool initialized() const { return eskf_.initialized(); }

  Eskf& eskf() { return eskf_; }  // for visual fixes (UpdatePosition2d, UpdateYaw)
  const Eskf& eskf() const { return eskf_; }
  const BaroHeight& baro() const { return baro_; }
  const EstimatorParams& params() const { return params_; }
  // GPS z minus height above take-off (valid once has_gps_height_offset()).
  double gps_height_offset_m() const { return gps_height_offset_m_; }
  bool has_gps_height_offset() const { return has_gps_height_offset_; }
  const GpsUpdateResult& last_gps_result() const { return last_gps_result_; }

 private:
  void ResetInitWindow();
  void TryInitialize(msgs::TimeNs t);

  EstimatorParams params_;
  Eskf eskf_;
  BaroHeight baro_;
  msgs::TimeNs t_latest_ = 0;

  // At-rest window.
  msgs::TimeNs init_start_ = 0;
  std::int64_t imu_count_ = 0;
  Eigen::Vector3d f_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_sq_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_sum_ = Eigen::Vector3d::Zero();
  std::int64_t mag_count_ = 0;
  Eigen::Vector3d mag_sum_ = Eigen::Vector3d::Zero();
  std::int64_t gps_count_ = 0;
  Eigen::Vector3d gps_sum_ = Eigen::Vector3d::Zero();
  double gps_last_accuracy_m_ = 0.0;

  bool has_gps_height_offset_ = false;
  double gps_height_offset_m_ = 0.0;
  bool stationary_ = false;
  bool gps_trusted_ = true;
  bool mag_excluded_ = false;
  bool baro_excluded_ = false;
  bool frame_from_gps_ = false;
  msgs::TimeNs last_zupt_ = 0;
  GpsUpdateResult last_gps_result_;
};

}  // namespace boomerang::nav

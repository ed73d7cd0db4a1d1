#pragma once
// The nav's watch on its own health (issue 18's integrity monitor; docs/failsafes.md):
// from what the nav itself knows, never the truth, a status of healthy / degraded /
// lost with the reasons, for the mission's failsafes and for whoever records the flight.
//   lost      the horizontal estimate has no support: the filter's own sigma is past
//             lost_sigma_m, or nothing has aided it (no position, no odometry) for
//             lost_after_s in flight;
//   degraded  it still steers, with less to go on: sigma past degraded_sigma_m, no
//             position fix for degraded_after_s in flight, map fixes inconsistent with
//             the filter (their mean NIS past its bound), or a sensor failing one of its
//             checks (stuck, silent, a bias estimate past its bound, refused by the
//             filter's chi-square gate again and again: barometer, GPS, odometry,
//             magnetometer; a field of the wrong strength, a frozen or blind
//             camera, a motor not giving its thrust);
//   healthy   otherwise.
// The failing checks are msgs::NavCheck bits (status().checks).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nav/integrity/nav_health_params.h"
#include "nav/integrity/stuck_detector.h"
#include "nav/integrity/window_mean.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

// What the monitor reads each step: the filter's state and running totals.
struct NavHealthInputs {
  msgs::TimeNs t = 0;
  bool flying = false;              // armed and off the ground (the mission says)
  bool gps_trusted = false;         // a GPS fix the nav believes, now
  double horizontal_sigma_m = 0.0;  // the filter's 1-sigma, larger axis
  std::int64_t position_fixes = 0;  // horizontal positions fused so far: GPS, map fixes, resets
  std::int64_t velocity_fixes = 0;  // odometry velocities fused so far
  double gyro_bias_radps = 0.0;     // the filter's bias estimates, largest axis
  double accel_bias_mps2 = 0.0;
  std::int64_t baro_refusals = 0;      // barometer heights refused or reset to, so far
  std::int64_t gps_refusals = 0;       // GPS positions refused or reset to, so far
  std::int64_t odometry_refusals = 0;  // odometry velocities refused, so far
  std::int64_t mag_refusals = 0;       // magnetometer headings refused, so far
  bool motor_failing = false;          // the motor monitor's verdict
};

class NavHealthMonitor {
 public:
  explicit NavHealthMonitor(const NavHealthParams& params);

  // The sensors as the nav receives them (stuck, silent, strength).
  void OnImu(const msgs::ImuSample& imu);
  void OnBaro(const msgs::BaroSample& baro);
  void OnMag(const msgs::MagSample& mag);
  // Each map fix offered to the filter: its NIS (2 dof), refused ones included.
  void OnMapFixNis(double nis);
  // Each camera frame: what the vision made of it (its time, bit for bit the previous
  // one, whether the front end looked at it and the features it found, its brightness,
  // the map alignment's scale), and the estimated height above take-off it was taken at.
  void OnFrame(const msgs::VisionFrameReport& frame, double height_m);

  // Judges the status; true when the state changed (status().reason then says why; it
  // is the reason as of the change).
  bool Update(const NavHealthInputs& in);
  const msgs::NavHealth& status() const { return status_; }
  // The mean NIS of the window's map fixes (0 before any).
  double map_fix_nis_mean() const { return nis_.mean(); }
  // The mean of the window's alignment scales less 1 (0 before any).
  double scale_error_mean() const { return scale_errors_.mean(); }

 private:
  std::string Reason(std::uint32_t failed, const NavHealthInputs& in) const;
  // The IMU's estimated white-noise sigma per sample, the largest axis: accelerometer
  // (which = 0) or gyro (1).
  double ImuNoise(int which) const;
  // Refusals per second over the window, decayed exponentially.
  double Rate(double rate, std::int64_t* last, std::int64_t now, double dt_s) const;

  NavHealthParams params_;
  msgs::NavHealth status_;
  std::array<StuckDetector<1>, 6> imu_stuck_;  // each axis of the accelerometer, then of the gyro
  StuckDetector<1> baro_stuck_;
  std::array<StuckDetector<1>, 3> mag_stuck_;  // each axis: one frozen axis is a stuck sensor
  bool flying_ = false;
  WindowMean nis_;  // the last nis_window map fixes' NIS
  std::int64_t position_fixes_ = -1, velocity_fixes_ = -1;
  msgs::TimeNs last_position_t_ = -1, last_aid_t_ = -1;
  msgs::TimeNs last_imu_t_ = -1, last_baro_t_ = -1, last_mag_t_ = -1, last_update_t_ = -1;
  std::int64_t baro_refusals_ = -1, gps_refusals_ = -1, odometry_refusals_ = -1, mag_refusals_ = -1;
  double baro_refusal_rate_ = 0.0, gps_refusal_rate_ = 0.0, odometry_refusal_rate_ = 0.0, mag_refusal_rate_ = 0.0;
  // The field's strength at rest: the mean of the first samples on the ground.
  double mag_rest_sum_ = 0.0;
  int mag_rest_count_ = 0;
  double mag_strength_ = 0.0;  // the latest sample's
  int frozen_run_ = 0, blind_run_ = 0, exposure_run_ = 0;
  msgs::TimeNs last_frame_t_ = -1;
  // The flight's reference brightness (a running mean of the well-exposed frames; < 0
  // before the first in flight).
  double reference_dn_ = -1.0;
  msgs::TimeNs reference_t_ = -1;
  WindowMean scale_errors_;  // the last scale_window alignment scales, less 1
  // The IMU's noise: per axis (accelerometer, then gyro) the last two samples and the
  // running mean of the squared second difference (6 sigma^2 for white noise).
  std::array<double, 6> imu_prev_{}, imu_prev2_{}, imu_d2_{};
  int imu_samples_ = 0;
  // The IMU's sample period (the shortest seen) and its missing samples per second.
  double imu_period_s_ = 0.0;
  double imu_missing_rate_ = 0.0;
  msgs::TimeNs last_imu_sample_t_ = -1;
};

}  // namespace boomerang::nav

#pragma once
// The integrity monitor's bounds (nav/integrity/nav_health.h). In a scenario: `nav.health:`.
#include "rig/base/params.h"

namespace boomerang::nav {

struct NavHealthParams {
  // The filter's own horizontal 1-sigma (the larger axis): past the first bound the
  // estimate is degraded (the autopilot's own steering bound,
  // estimator.position_valid_sigma_m, is 5 m), past the second it is lost, m.
  double degraded_sigma_m = 5.0;
  double lost_sigma_m = 50.0;
  // In flight with no horizontal position fused (GPS or a map fix) for this long:
  // degraded, s.
  double degraded_after_s = 10.0;
  // ... and with no horizontal aiding of any kind (position or odometry velocity) for
  // this long: lost (pure inertial dead reckoning drifts with the square of time), s.
  // Beyond jammer_loiter's planned 60 s hold on dead reckoning.
  double lost_after_s = 90.0;
  // Map fixes' innovation consistency: the mean NIS (2 degrees of freedom) of the last
  // nis_window fixes offered to the filter (refused ones included, each capped at 100)
  // above this is inconsistent: degraded. A consistent filter's mean of 20 stays under
  // the chi-square(40)/20 99.9 % point, 3.70; the bound leaves room for the localiser's
  // covariance being an approximation (no healthy flight of docs/failsafes.md crossed it).
  int nis_window = 20;
  double nis_mean_bound = 6.0;
  // A sensor whose samples repeat bit for bit this many times in flight is stuck (a
  // real one's noise never repeats): degraded, and named.
  int stuck_samples = 25;
  // A sensor with no sample for this long is silent: degraded, and named (the IMU at
  // 1 kHz, the magnetometer at 100 Hz and the barometer at 50 Hz miss 25 samples or more), s.
  double silent_after_s = 0.5;
  // IMU samples missing (a gap between two longer than the shortest seen counts the
  // samples it lost), per second over 1 s, in flight: past this the IMU is intermittent
  // (a working one at 1 kHz misses none), 1/s.
  double imu_missing_bound_hz = 20.0;
  // The filter's own bias estimates past these are no MEMS part's bias but a failure
  // the filter is absorbing (the turn-on biases are 0.0017 rad/s and 0.05 m/s^2, 1-sigma):
  // rad/s, m/s^2.
  double gyro_bias_bound_radps = 0.05;
  double accel_bias_bound_mps2 = 0.5;
  // The filter's chi-square gate refusing (or the filter resetting to) a sensor more than
  // this often, as a rate over refusal_window_s: the barometer, the GPS, the odometry or
  // the magnetometer disagrees with everything else, 1/s and s.
  double refusal_rate_bound_hz = 1.0;
  double refusal_window_s = 10.0;
  // The field's strength in flight more than this fraction from its strength at rest
  // before the take-off: a magnetometer (or a magnet) gone wrong.
  double mag_strength_tolerance = 0.25;
  // Camera frames in flight: this many in a row bit for bit the same (frozen), or this
  // many of those the front end looked at in a row with fewer than blind_features
  // features (dark, overexposed, fogged, or ground without texture). Blindness is judged
  // only at an estimated height of camera_min_height_m or more: lower, the orthophoto's
  // texels grow past the camera's pixels and the rendered view is too soft for features
  // (healthy trial descents over Autzen fall under 10 features between 20 and 8 m,
  // depending on the ground and the camera's gain and contrast). A property of the
  // world's imagery, not of the camera: set it for the orthophoto flown.
  int frozen_frames = 3;
  int blind_frames = 20;
  int blind_features = 10;
  double camera_min_height_m = 30.0;
  // In flight with frames seen before, none for this long: the camera is silent, s.
  double camera_silent_after_s = 1.0;
  // This many frames in a row darker or brighter than these means (grey levels 0-255):
  // a lens covered, a sensor that stopped exposing, or one blinded.
  // A frame darker than dark_fraction of the flight's reference brightness (the mean of
  // the frames judged well exposed, time constant exposure_reference_s) is dark too: a
  // gain or a lens gone wrong suddenly, where the ground's brightness changes slowly.
  int exposure_frames = 10;
  double dark_mean_dn = 20.0;
  double bright_mean_dn = 235.0;
  double dark_fraction = 0.4;
  double exposure_reference_s = 30.0;
  // The map fixes' scale (the true height over the one the features were projected with)
  // averaged over the last scale_window alignments at camera_min_height_m or more: off 1
  // by more than scale_error_bound, the height is wrong (a barometer drifting, biased or
  // scaled; a healthy flight's scatter is 0.002 a fix).
  int scale_window = 10;
  double scale_error_bound = 0.03;
  // The IMU's white noise in flight, estimated from each axis's second differences over
  // 1 s (the motion's own contribution at 1 kHz is a fraction of a milli-unit; the
  // estimates restart on the ground, where a touchdown's shock is no noise): past these
  // it is no working MEMS part (the datasheet's are 0.003 rad/s and 0.09 m/s^2 a sample).
  double gyro_noise_bound_radps = 0.02;
  double accel_noise_bound_mps2 = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("degraded_sigma_m", degraded_sigma_m, "m", Range::Positive());
    a->Visit("lost_sigma_m", lost_sigma_m, "m", Range::Positive());
    a->Check(lost_sigma_m >= degraded_sigma_m, "lost_sigma_m", "must be >= degraded_sigma_m");
    a->Visit("degraded_after_s", degraded_after_s, "s", Range::Positive());
    a->Visit("lost_after_s", lost_after_s, "s", Range::Positive());
    a->Visit("nis_window", nis_window, "", Range::Between(2, 1000));
    a->Visit("nis_mean_bound", nis_mean_bound, "", Range::Positive());
    a->Visit("stuck_samples", stuck_samples, "", Range::Between(2, 100000));
    a->Visit("silent_after_s", silent_after_s, "s", Range::Positive());
    a->Visit("imu_missing_bound_hz", imu_missing_bound_hz, "1/s", Range::Positive());
    a->Visit("gyro_bias_bound_radps", gyro_bias_bound_radps, "rad/s", Range::Positive());
    a->Visit("accel_bias_bound_mps2", accel_bias_bound_mps2, "m/s^2", Range::Positive());
    a->Visit("refusal_rate_bound_hz", refusal_rate_bound_hz, "1/s", Range::Positive());
    a->Visit("refusal_window_s", refusal_window_s, "s", Range::Positive());
    a->Visit("mag_strength_tolerance", mag_strength_tolerance, "", Range::Above(0, 10));
    a->Visit("frozen_frames", frozen_frames, "", Range::Between(2, 100000));
    a->Visit("blind_frames", blind_frames, "", Range::Between(1, 100000));
    a->Visit("blind_features", blind_features, "", Range::Between(0, 100000));
    a->Visit("camera_min_height_m", camera_min_height_m, "m", Range::Between(0, 10000));
    a->Visit("camera_silent_after_s", camera_silent_after_s, "s", Range::Positive());
    a->Visit("exposure_frames", exposure_frames, "", Range::Between(1, 100000));
    a->Visit("dark_mean_dn", dark_mean_dn, "DN", Range::Between(0, 255));
    a->Visit("bright_mean_dn", bright_mean_dn, "DN", Range::Between(0, 255));
    a->Visit("dark_fraction", dark_fraction, "", Range::Between(0, 1));
    a->Visit("exposure_reference_s", exposure_reference_s, "s", Range::Positive());
    a->Visit("scale_window", scale_window, "", Range::Between(1, 1000));
    a->Visit("scale_error_bound", scale_error_bound, "", Range::Above(0, 1));
    a->Visit("gyro_noise_bound_radps", gyro_noise_bound_radps, "rad/s", Range::Positive());
    a->Visit("accel_noise_bound_mps2", accel_noise_bound_mps2, "m/s^2", Range::Positive());
  }
};

}  // namespace boomerang::nav

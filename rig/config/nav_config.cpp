// YAML -> nav Params: controller gains (on top of a profile), estimator, mission.
#include <cmath>

#include "nav/vision/feature_detector.h"
#include "rig/config/scenario_config.h"

namespace boomerang::rig {

namespace {
constexpr double kDegToRad = 0.017453292519943295;

template <class E>
void GetEnum(ConfigNode& n, const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& names) {
  std::string current;
  std::vector<std::string> choices;
  for (const auto& [name, value] : names) {
    choices.push_back(name);
    if (value == out) current = name;
  }
  n.GetChoice(key, current, choices);
  for (const auto& [name, value] : names) {
    if (name == current) out = value;
  }
}
}  // namespace

void BindPid(ConfigNode& n, nav::PidParams& p) {
  n.Get("kp", p.kp);
  n.Get("ki", p.ki);
  n.Get("kd", p.kd);
  n.Get("output_min", p.output_min);
  n.Get("output_max", p.output_max);
  if (p.output_min > p.output_max) n.Fail("output_min", "must not exceed output_max");
  n.Get("integral_limit", p.integral_limit, Range::NonNegative());
  GetEnum(n, "derivative_mode", p.derivative_mode,
          {{"per_step", nav::DerivativeMode::kPerStep}, {"per_second", nav::DerivativeMode::kPerSecond}});
  GetEnum(n, "integral_mode", p.integral_mode,
          {{"per_step", nav::IntegralMode::kPerStep}, {"per_second", nav::IntegralMode::kPerSecond}});
  GetEnum(n, "derivative_source", p.derivative_source,
          {{"error", nav::DerivativeSource::kError}, {"measurement", nav::DerivativeSource::kMeasurement}});
  n.Get("derivative_lpf_hz", p.derivative_lpf_hz, Range::NonNegative());
  n.Get("incremental", p.incremental);
  n.Finish();
}

void BindStabiliser(ConfigNode& n, nav::StabiliserParams& p) {
  const std::pair<const char*, nav::PidParams*> loops[] = {
      {"roll_angle", &p.roll_angle},     {"roll_rate", &p.roll_rate},         {"pitch_angle", &p.pitch_angle},
      {"pitch_rate", &p.pitch_rate},     {"yaw_angle", &p.yaw_angle},         {"yaw_rate", &p.yaw_rate},
      {"height_position", &p.height_position}, {"height_speed", &p.height_speed}, {"height_accel", &p.height_accel}};
  for (const auto& [key, pid] : loops) {
    ConfigNode c = n.Child(key);
    BindPid(c, *pid);
  }
  n.Get("rate_hz", p.rate_hz, Range::Between(1e-6, 10000));
  n.Get("angle_scale", p.angle_scale, Range::Positive());
  n.Get("rate_scale", p.rate_scale, Range::Positive());
  n.Get("height_scale", p.height_scale, Range::Positive());
  n.Get("speed_scale", p.speed_scale, Range::Positive());
  n.Get("accel_scale", p.accel_scale, Range::Positive());
  n.Get("height_accel_feedforward", p.height_accel_feedforward, Range::NonNegative());
  n.Get("attitude_output_scale", p.attitude_output_scale, Range::Positive());
  n.Get("collective_output_scale", p.collective_output_scale, Range::Positive());
  double max_tilt_deg = p.max_tilt_rad / kDegToRad;
  n.Get("max_tilt_deg", max_tilt_deg, Range::Between(1e-6, 89.999));
  p.max_tilt_rad = max_tilt_deg * kDegToRad;
  n.Get("tilt_compensation", p.tilt_compensation);
  GetEnum(n, "mixer", p.mixer.mode, {{"additive", nav::MixerMode::kAdditive}, {"wrench", nav::MixerMode::kWrench}});
  n.Finish();
}

void BindAutopilot(ConfigNode& n, nav::PtpAutopilotParams& p) {
  const std::pair<const char*, nav::PidParams*> loops[] = {
      {"x_position", &p.x_position},         {"x_speed", &p.x_speed},         {"x_accel", &p.x_accel},
      {"north_position", &p.north_position}, {"north_speed", &p.north_speed}, {"north_accel", &p.north_accel}};
  for (const auto& [key, pid] : loops) {
    ConfigNode c = n.Child(key);
    BindPid(c, *pid);
  }
  n.Get("rate_hz", p.rate_hz, Range::Between(1e-6, 10000));
  n.Get("max_speed_mps", p.max_speed_mps, Range::Positive());
  double max_tilt_deg = p.max_tilt_rad / kDegToRad;
  n.Get("max_tilt_deg", max_tilt_deg, Range::Between(1e-6, 89.999));
  p.max_tilt_rad = max_tilt_deg * kDegToRad;
  GetEnum(n, "yaw_mode", p.yaw_mode, {{"fixed", nav::PtpYawMode::kFixed}, {"hold_current", nav::PtpYawMode::kHoldCurrent}});
  n.Get("position_scale", p.position_scale, Range::Positive());
  n.Get("speed_scale", p.speed_scale, Range::Positive());
  n.Get("accel_scale", p.accel_scale, Range::Positive());
  n.Get("accel_feedforward", p.accel_feedforward, Range::NonNegative());
  n.Get("accel_output_scale", p.accel_output_scale, Range::Positive());
  n.Finish();
}

void BindEstimator(ConfigNode& n, nav::EstimatorParams& p) {
  nav::EskfParams& e = p.eskf;
  n.Get("init_duration_s", p.init_duration_s, Range::Between(1e-3, 60));
  n.Get("init_max_accel_std_mps2", p.init_max_accel_std_mps2, Range::NonNegative());
  n.Get("init_mag_timeout_s", p.init_mag_timeout_s, Range::NonNegative());
  n.Get("baro_reference_samples", p.baro_reference_samples, Range::AtLeast(1));
  n.Get("use_gps", p.use_gps);
  n.Get("use_mag", p.use_mag);
  n.Get("use_baro", p.use_baro);
  n.Get("zupt_sigma_mps", p.zupt_sigma_mps, Range::Positive());
  n.Get("zupt_period_s", p.zupt_period_s, Range::Positive());
  n.Get("accel_noise_density", e.accel_noise_density, Range::Positive());
  n.Get("gyro_noise_density", e.gyro_noise_density, Range::Positive());
  n.Get("accel_bias_random_walk", e.accel_bias_random_walk, Range::NonNegative());
  n.Get("gyro_bias_random_walk", e.gyro_bias_random_walk, Range::NonNegative());
  n.Get("baro_bias_random_walk", e.baro_bias_random_walk, Range::NonNegative());
  n.Get("baro_sigma_m", e.baro_sigma_m, Range::Positive());
  n.Get("mag_heading_sigma_rad", e.mag_heading_sigma_rad, Range::Positive());
  n.Get("gps_velocity_sigma_mps", e.gps_velocity_sigma_mps, Range::Positive());
  n.Get("gps_position_gate_chi2", e.gps_position_gate_chi2, Range::Positive());
  n.Get("gps_velocity_gate_chi2", e.gps_velocity_gate_chi2, Range::Positive());
  n.Get("gps_reset_after_rejections", e.gps_reset_after_rejections, Range::NonNegative());
  n.Get("position_valid_sigma_m", e.position_valid_sigma_m, Range::Positive());
  n.Get("gps_use_vertical", e.gps_use_vertical);
  n.Get("gps_horizontal_sigma_m", e.gps_horizontal_sigma_m, Range::Positive());
  n.Get("gps_vertical_sigma_m", e.gps_vertical_sigma_m, Range::Positive());
  n.Get("gps_min_sigma_m", e.gps_min_sigma_m, Range::Positive());
  n.Get("gps_bias_sigma_m", e.gps_bias_sigma_m, Range::NonNegative());
  n.Get("gps_bias_time_constant_s", e.gps_bias_time_constant_s, Range::Positive());
  n.Get("gps_white_sigma_m", e.gps_white_sigma_m, Range::Positive());
  n.Get("initial_position_sigma_m", e.initial_position_sigma_m, Range::Positive());
  n.Get("initial_height_sigma_m", e.initial_height_sigma_m, Range::Positive());
  n.Get("initial_velocity_sigma_mps", e.initial_velocity_sigma_mps, Range::Positive());
  n.Get("initial_tilt_sigma_rad", e.initial_tilt_sigma_rad, Range::Positive());
  n.Get("initial_yaw_sigma_rad", e.initial_yaw_sigma_rad, Range::Positive());
  n.Get("init_gyro_bias_from_rest", e.init_gyro_bias_from_rest);
  n.Get("baro_gate_chi2", e.baro_gate_chi2, Range::Positive());
  n.Get("baro_reset_after_rejections", e.baro_reset_after_rejections, Range::NonNegative());
  n.Get("baro_reset_velocity_sigma_mps", e.baro_reset_velocity_sigma_mps, Range::Positive());
  n.Get("accel_clip_velocity_sigma_mps", e.accel_clip_velocity_sigma_mps, Range::NonNegative());
  n.Get("mag_gate_chi2", e.mag_gate_chi2, Range::Positive());
  n.Get("mag_inclination_tolerance_rad", e.mag_inclination_tolerance_rad, Range::NonNegative());
  n.Get("position2d_gate_chi2", e.position2d_gate_chi2, Range::Positive());
  n.Get("yaw_gate_chi2", e.yaw_gate_chi2, Range::Positive());
  n.Get("history_period_s", e.history_period_s, Range::Between(1e-4, 0.1));
  n.Get("max_measurement_age_s", e.max_measurement_age_s, Range::Positive());
  n.Get("initial_baro_bias_sigma_m", e.initial_baro_bias_sigma_m, Range::Positive());
  n.Get("initial_accel_bias_sigma_mps2", e.initial_accel_bias_sigma_mps2, Range::Positive());
  n.Get("initial_gyro_bias_sigma_radps", e.initial_gyro_bias_sigma_radps, Range::Positive());
  n.Finish();
}

void BindMission(ConfigNode& n, nav::MissionParams& p) {
  n.Get("takeoff_height_m", p.takeoff_height_m, Range::Positive());
  n.Get("climb_speed_mps", p.climb_speed_mps, Range::Positive());
  n.Get("descent_speed_mps", p.descent_speed_mps, Range::Positive());
  n.Get("land_slow_height_m", p.land_slow_height_m, Range::NonNegative());
  n.Get("land_speed_mps", p.land_speed_mps, Range::Positive());
  n.Get("acceptance_radius_m", p.acceptance_radius_m, Range::Positive());
  n.Get("acceptance_height_m", p.acceptance_height_m, Range::Positive());
  if (n.Has("route")) p.route.clear();
  for (ConfigNode& w : n.Items("route")) {
    nav::Waypoint wp;
    w.Get("position_m", wp.p_W);
    w.Get("hold_s", wp.hold_s, Range::NonNegative());
    if (!w.Has("position_m")) w.Fail("position_m", "a waypoint needs position_m: [x, y, height]");
    w.Finish();
    p.route.push_back(wp);
  }
  GetEnum(n, "end_action", p.end_action,
          {{"land", nav::EndAction::kLand}, {"return_and_land", nav::EndAction::kReturnAndLand}});
  GetEnum(n, "on_jam", p.on_jam,
          {{"continue", nav::JamAction::kContinue}, {"hold", nav::JamAction::kHold}, {"return_home", nav::JamAction::kReturnHome}});
  GetEnum(n, "return_route", p.return_route,
          {{"retrace", nav::ReturnRoute::kRetrace}, {"direct", nav::ReturnRoute::kDirect}});
  n.Get("home_hold_s", p.home_hold_s, Range::NonNegative());
  n.Get("jam_confirm_s", p.jam_confirm_s, Range::NonNegative());
  n.Get("jam_hold_s", p.jam_hold_s, Range::NonNegative());
  n.Get("touchdown_height_m", p.touchdown_height_m, Range::Positive());
  n.Get("touchdown_speed_mps", p.touchdown_speed_mps, Range::Positive());
  n.Get("touchdown_confirm_s", p.touchdown_confirm_s, Range::NonNegative());
  n.Get("touchdown_setpoint_gap_m", p.touchdown_setpoint_gap_m, Range::Positive());
  n.Get("touchdown_thrust_ramp_s", p.touchdown_thrust_ramp_s, Range::Positive());
  n.Get("max_mission_s", p.max_mission_s, Range::Positive());
  n.Finish();
}

void BindVisualNavigation(ConfigNode& n, nav::VisualNavigationParams& p) {
  nav::FeatureDetectorParams& d = p.frontend.detector;
  n.GetChoice("detector", d.name, nav::FeatureDetector::DetectorNames());
  n.Get("max_features", d.max_features, Range::Between(1, 100000));
  n.Get("adapt_fast_threshold", d.adapt_fast_threshold);
  n.Get("min_distance_px", d.min_distance_px, Range::Between(0, 1000));
  n.Get("fast_threshold", d.fast_threshold, Range::Between(1, 255));
  n.Get("clahe_clip_limit", p.frontend.clahe_clip_limit, Range::Between(0, 40));
  GetEnum(n, "undistort", p.frontend.undistort_mode,
          {{"keypoints", nav::UndistortMode::kKeypoints}, {"frame", nav::UndistortMode::kFrame}});
  n.Get("cell_size_m", p.map.cell_size_m, Range::Between(0.01, 10000));
  n.Get("max_points_per_cell", p.map.max_points_per_cell, Range::Between(1, 1000000));
  n.Get("map_every_n_frames", p.map_every_n_frames, Range::Between(1, 1000));
  n.Get("min_map_height_m", p.min_map_height_m, Range::Positive());
  n.Get("min_point_age_s", p.min_point_age_s, Range::NonNegative());
  n.Get("match_ratio", p.localizer.match.ratio, Range::Between(0.01, 1));
  n.Get("min_inliers", p.localizer.alignment.min_inliers, Range::Between(3, 100000));
  n.Get("use_odometry", p.use_odometry);
  n.Get("spoof_distance_m", p.spoof_distance_m, Range::Positive());
  n.Finish();
}

}  // namespace boomerang::rig

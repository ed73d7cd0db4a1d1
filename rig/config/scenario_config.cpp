#include "rig/config/scenario_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "nav/control/gain_profile.h"
#include "physics/airframe.h"
#if BOOMERANG_WITH_EGL
#include "render/camera_model.h"
#endif
#include "rig/config/render_config.h"
#include "rig/rate.h"
#include "nav/vision/camera_intrinsics_cv.h"

namespace boomerang::rig {

namespace {
namespace fs = std::filesystem;
constexpr double kDegToRad = 0.017453292519943295;

// Line of a dotted key in the tree, 0 if absent.
int LineOfKey(const YAML::Node& root, const std::string& dotted) {
  YAML::Node n = root;
  std::string::size_type start = 0;
  while (true) {
    const auto dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot - start);
    if (!n.IsMap() || !n[part].IsDefined()) return 0;
    n = n[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

void BindAirframeSection(ConfigNode& root, Scenario& s) {
  if (!root.Has("airframe")) return;
  const YAML::Node& a = root.yaml()["airframe"];
  const fs::path base = fs::path(s.path).parent_path();
  if (a.IsScalar()) {  // airframe: path/to/file.yaml
    root.Skip("airframe");
    s.airframe_file = (base / a.Scalar()).lexically_normal().string();
    ConfigNode file = ConfigNode::LoadFile(s.airframe_file);
    BindAirframe(file, s.airframe);
    return;
  }
  ConfigNode node = root.Child("airframe");  // airframe: {file: ..., overrides...}
  std::string file;
  node.Get("file", file);
  if (!file.empty()) {
    s.airframe_file = (base / file).lexically_normal().string();
    ConfigNode from_file = ConfigNode::LoadFile(s.airframe_file);
    BindAirframe(from_file, s.airframe);
  }
  BindAirframe(node, s.airframe);
}

std::string Relative(const Scenario& s, const std::string& file) {
  return (fs::path(s.path).parent_path() / file).lexically_normal().string();
}

void BindCameraSection(ConfigNode& root, Scenario& s) {
  ConfigNode node = root.Child("camera");
  s.camera.file = Relative(s, "../cameras/imx219_640x480.yaml");
  std::string file;
  node.Get("file", file);
  if (!file.empty()) s.camera.file = Relative(s, file);
  if (fs::exists(s.camera.file) || !file.empty()) s.camera.params = LoadCameraParams(s.camera.file);
  node.Get("enabled", s.camera.enabled);
  ConfigNode blackout = node.Child("blackout");
  blackout.Get("start_s", s.camera.blackout_start_s, Range::NonNegative());
  blackout.Get("duration_s", s.camera.blackout_duration_s, Range::NonNegative());
  blackout.Finish();
  ConfigNode calib = node.Child("calibration_error");
  calib.Get("focal_scale", s.camera.calibration_error.focal_scale, Range::Between(0.5, 2.0));
  std::vector<double> pp;
  calib.Get("principal_point_px", pp, Range::Between(-1000, 1000));
  if (!pp.empty()) {
    if (pp.size() != 2) calib.Fail("principal_point_px", "expected [dx, dy]");
    s.camera.calibration_error.principal_point_px = Eigen::Vector2d(pp[0], pp[1]);
  }
  calib.Finish();
  BindCameraParams(node, s.camera.params);  // keys on top of the file; rejects unknown ones
}

void BindWorldSection(ConfigNode& root, Scenario& s) {
  s.world_file = Relative(s, "../worlds/generated.yaml");
  if (root.Has("world") && root.yaml()["world"].IsScalar()) {
    std::string file;
    root.Get("world", file);
    s.world_file = Relative(s, file);
    s.world = LoadWorldParams(s.world_file);
    return;
  }
  ConfigNode node = root.Child("world");
  std::string file;
  node.Get("file", file);
  if (!file.empty()) s.world_file = Relative(s, file);
  if (fs::exists(s.world_file) || !file.empty()) s.world = LoadWorldParams(s.world_file);
  if (node.yaml().size() > (file.empty() ? 0u : 1u)) BindWorldParams(node, s.world);
  else node.Finish();
}

void BindControl(ConfigNode& root, Scenario& s) {
  ConfigNode control = root.Child("control");
  std::string profile = s.gain_profile;
  const auto names = nav::GainProfileNames();
  control.GetChoice("profile", profile, names);
  s.gain_profile = profile;
  s.nav.gains = nav::GainProfileByName(profile);
  ConfigNode stab = control.Child("stabiliser");
  BindStabiliser(stab, s.nav.gains.stabiliser);
  ConfigNode ap = control.Child("autopilot");
  BindAutopilot(ap, s.nav.gains.autopilot);
  control.Finish();
}

// The nav stack's own knowledge of its vehicle and of where it flies: the nominal
// airframe (for the mixer), the field direction, the IMU rate. Copied from the scenario
// the way a real autopilot is configured, not read from the simulation.
void DeriveNavParams(Scenario& s) {
  nav::StabiliserParams& st = s.nav.gains.stabiliser;
  const physics::MotorMounts mounts = physics::MotorMountsFor(s.airframe);
  for (int i = 0; i < msgs::kMotorCount; ++i) {
    st.mixer.p_BM[i] = mounts[i].p_BM;
    st.mixer.spin[i] = mounts[i].spin_direction;
  }
  const physics::MotorParams& m = s.airframe.motor;
  st.mixer.thrust_coefficient = m.thrust_coefficient_n_per_rpm2;
  st.mixer.max_rpm = m.max_rpm;
  if (m.torque_model == physics::TorqueModel::kLinear) {
    st.mixer.torque_model = nav::TorqueModel::kLinear;
    st.mixer.torque_coefficient = m.torque_coefficient_nm_per_rpm;
  } else {
    st.mixer.torque_model = nav::TorqueModel::kQuadratic;
    st.mixer.torque_coefficient = m.torque_coefficient_nm_per_rpm2;
  }
  st.hover_power = physics::HoverPower(s.airframe, s.environment.gravity_mps2);

  s.sensors.barometer.ground_altitude_m = s.environment.ground_altitude_m;
  nav::EskfParams& e = s.nav.estimator.eskf;
  e.gravity_mps2 = s.environment.gravity_mps2;
  e.mag_declination_rad = s.sensors.magnetometer.declination_deg * kDegToRad;
  e.mag_inclination_rad = s.sensors.magnetometer.inclination_deg * kDegToRad;
  s.nav.imu_rate_hz = s.sensors.imu.rate_hz;

  // The camera the nav believes it has: the scenario's model, as a calibration would give
  // it (render::CameraModel derives the intrinsics from the optics the same way).
  nav::VisualNavigationParams& v = s.nav.vision;
  v.enabled = s.camera.enabled;
#if BOOMERANG_WITH_EGL
  if (v.enabled) {
    const render::CameraModel model(s.camera.params);
    SetImageSize(v.camera, cv::Size(model.width(), model.height()));
    SetCameraMatrix(v.camera, model.CameraMatrix());
    // A calibration is never exact: the nav may be given a slightly wrong model.
    const CameraCalibrationError& err = s.camera.calibration_error;
    v.camera.camera_matrix(0, 0) *= err.focal_scale;
    v.camera.camera_matrix(1, 1) *= err.focal_scale;
    v.camera.camera_matrix(0, 2) += err.principal_point_px.x();
    v.camera.camera_matrix(1, 2) += err.principal_point_px.y();
    const render::BrownConrady& k = model.distortion();
    SetDistortion(v.camera, cv::Vec<double, 5>(k.k1, k.k2, k.p1, k.p2, k.k3));
    v.camera_rate_hz = s.camera.params.rate_hz;
    v.frontend.projection.p_BC = s.camera.params.p_BC;
    v.frontend.gimbal_level = s.camera.params.gimbal_level;
  }
#else
  v.enabled = false;  // no renderer, no frames (the camera task reports it)
#endif
  s.nav.gains.autopilot.yaw_rad = s.home.yaw_deg * kDegToRad;
}

void CheckRates(const ConfigNode& root, const Scenario& s) {
  const std::pair<const char*, double> rates[] = {
      {"sensors.imu.rate_hz", s.sensors.imu.rate_hz},
      {"sensors.magnetometer.rate_hz", s.sensors.magnetometer.rate_hz},
      {"sensors.barometer.rate_hz", s.sensors.barometer.rate_hz},
      {"sensors.gps.rate_hz", s.sensors.gps.rate_hz},
      {"sensors.rc.rate_hz", s.sensors.rc.rate_hz},
      {"control.stabiliser.rate_hz", s.nav.gains.stabiliser.rate_hz},
      {"control.autopilot.rate_hz", s.nav.gains.autopilot.rate_hz},
      {"record.rate_hz", s.record.rate_hz},
      {"nav.filter_rate_hz", s.nav.filter_rate_hz},
      {"camera.rate_hz", s.camera.params.rate_hz},
  };
  for (const auto& [key, rate] : rates) {
    try {
      TaskRate(key, rate, s.physics_rate_hz);
    } catch (const RateError& e) {
      throw ConfigError(root.file(), LineOfKey(root.yaml(), key), key, e.what());
    }
  }
  const double ratio = s.sensors.imu.rate_hz / s.nav.filter_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) {
    throw ConfigError(root.file(), LineOfKey(root.yaml(), "nav.filter_rate_hz"), "nav.filter_rate_hz",
                      "must divide the IMU rate");
  }
}
}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigNode root = ConfigNode::LoadFile(path);
  for (const auto& o : overrides) root.ApplyOverride(o);
  // A misspelt top-level key is reported before any file it names is opened.
  static const char* const kSections[] = {"name", "description", "physics_rate_hz", "duration_s", "seed", "airframe",
                                          "home", "environment", "sensors", "jammer", "spoofer", "control", "estimator",
                                          "mission", "nav", "camera", "world", "record", "trials"};
  for (auto it = root.yaml().begin(); it != root.yaml().end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(std::begin(kSections), std::end(kSections), key) == std::end(kSections)) {
      root.Fail(key, "unknown key");
    }
  }

  Scenario s;
  s.path = path;
  s.name = fs::path(path).stem().string();
  root.Get("name", s.name);
  root.Get("description", s.description);
  root.Get("physics_rate_hz", s.physics_rate_hz, Range::Between(1, 100000));
  if (1'000'000'000 % s.physics_rate_hz != 0) root.Fail("physics_rate_hz", "must divide one second into whole nanoseconds");
  root.Get("duration_s", s.duration_s, Range::Between(1e-3, 1e6));
  root.Get("seed", s.seed);

  BindAirframeSection(root, s);
  ConfigNode home = root.Child("home");
  std::vector<double> home_xy;
  home.Get("position_m", home_xy);
  if (!home_xy.empty()) {
    if (home_xy.size() != 2) home.Fail("position_m", "expected [x, y]");
    s.home.position_m = Eigen::Vector2d(home_xy[0], home_xy[1]);
  }
  home.Get("yaw_deg", s.home.yaw_deg, Range::Between(-360, 360));
  home.Finish();

  ConfigNode env = root.Child("environment");
  BindEnvironment(env, s.environment);
  ConfigNode sensors = root.Child("sensors");
  BindSensors(sensors, s.sensors);
  ConfigNode jammer = root.Child("jammer");
  BindJammer(jammer, s.jammer);
  s.jammer.switch_on_origin_W = s.home.position_m;
  ConfigNode spoofer = root.Child("spoofer");
  BindSpoofer(spoofer, s.spoofer);
  BindControl(root, s);
  ConfigNode est = root.Child("estimator");
  BindEstimator(est, s.nav.estimator);
  ConfigNode mission = root.Child("mission");
  BindMission(mission, s.nav.mission);
  ConfigNode nav = root.Child("nav");
  nav.Get("filter_rate_hz", s.nav.filter_rate_hz, Range::Positive());
  nav.Get("arm_delay_s", s.nav.arm_delay_s, Range::NonNegative());
  ConfigNode vision = nav.Child("vision");
  BindVisualNavigation(vision, s.nav.vision);
  nav.Finish();
  BindCameraSection(root, s);
  BindWorldSection(root, s);
  ConfigNode record = root.Child("record");
  record.Get("rate_hz", s.record.rate_hz, Range::Positive());
  record.Finish();
  root.Skip("trials");  // Monte Carlo variations: read by tools/trials, not part of one flight
  root.Finish();

  DeriveNavParams(s);
  CheckRates(root, s);
  return s;
}

}  // namespace boomerang::rig

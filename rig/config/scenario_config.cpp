#include "rig/config/scenario_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "nav/control/gain_profile.h"
#include "physics/airframe.h"
#if BOOMERANG_WITH_EGL
#include "render/camera_model.h"
#endif
#include "nav/vision/camera_intrinsics_cv.h"
#include "rig/config/param_binder.h"
#include "rig/config/render_config.h"
#include "rig/pilot/pilot_model.h"
#include "rig/rate.h"

namespace boomerang::rig {

// data/compute/*.yaml, embedded at build time (rig/CMakeLists.txt).
extern const char* const kComputeProfilePc;
extern const char* const kComputeProfileJetsonTx2;

namespace {
namespace fs = std::filesystem;

std::string BuiltInComputeProfile(const std::string& profile) {
  return profile == "pc" ? kComputeProfilePc : kComputeProfileJetsonTx2;
}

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

// Line of the i-th item of the top-level `faults` list, 0 if unknown.
int FaultLine(const ConfigNode& root, std::size_t i) {
  const YAML::Node& faults = root.yaml()["faults"];
  if (!faults.IsSequence() || i >= faults.size()) return 0;
  return faults[i].Mark().line >= 0 ? faults[i].Mark().line + 1 : 0;
}

// An airframe file holds the airframe's keys, and a name and description of itself.
void BindAirframeFile(const std::string& path, physics::AirframeParams& p) {
  ConfigNode file = ConfigNode::LoadFile(path);
  file.Skip("name");
  file.Skip("description");
  Bind(file, p);
}

void BindAirframeSection(ConfigNode& root, Scenario& s) {
  if (!root.Has("airframe")) return;
  const YAML::Node& a = root.yaml()["airframe"];
  const fs::path base = fs::path(s.path).parent_path();
  if (a.IsScalar()) {  // airframe: path/to/file.yaml
    root.Skip("airframe");
    s.airframe_file = (base / a.Scalar()).lexically_normal().string();
    BindAirframeFile(s.airframe_file, s.airframe);
    return;
  }
  ConfigNode node = root.Child("airframe");  // airframe: {file: ..., overrides...}
  std::string file;
  node.Get("file", file);
  if (!file.empty()) {
    s.airframe_file = (base / file).lexically_normal().string();
    BindAirframeFile(s.airframe_file, s.airframe);
  }
  node.Skip("name");
  node.Skip("description");
  Bind(node, s.airframe);
}

std::string Relative(const Scenario& s, const std::string& file) {
  return (fs::path(s.path).parent_path() / file).lexically_normal().string();
}

void BindCameraSection(ConfigNode& root, Scenario& s) {
  ConfigNode node = root.Child("camera");
  // The camera file first (the shipped IMX219 by default), the scenario's keys on top.
  std::string file;
  node.Get("file", file);
  const std::string path = Relative(s, file.empty() ? "../cameras/imx219_640x480.yaml" : file);
  if (fs::exists(path) || !file.empty()) s.camera.params = LoadCameraParams(path);
  Bind(node, s.camera);
  s.camera.file = path;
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
  if (node.yaml().size() > (file.empty() ? 0u : 1u)) {
    BindWorldParams(node, s.world);
  } else {
    node.Finish();
  }
}

// The compute profile first, the scenario's keys on top; `ideal` reads none. The
// profile is `file` (relative to the scenario) when given, else data/compute/<profile>.yaml
// as built into the binary (rig/CMakeLists.txt embeds it), so a scenario anywhere finds it.
void BindTimingSection(ConfigNode& root, Scenario& s) {
  ConfigNode node = root.Child("timing");
  std::string profile = "ideal";
  std::vector<std::string> names;
  for (const auto& [name, value] : kTimingProfileNames) names.push_back(name);
  node.GetChoice("profile", profile, names);
  std::string file;
  node.Get("file", file);
  if (!file.empty()) {
    s.timing.file = Relative(s, file);
    ConfigNode profile_file = ConfigNode::LoadFile(s.timing.file);
    Bind(profile_file, s.timing.compute);
  } else if (profile != "ideal") {
    s.timing.file = "data/compute/" + profile + ".yaml (built in)";
    ConfigNode profile_file = ConfigNode::FromString(BuiltInComputeProfile(profile), s.timing.file);
    Bind(profile_file, s.timing.compute);
  }
  Bind(node, s.timing);
}

// The pilot's timeline is read now, so a bad one stops the run before it starts (its
// errors name the CSV's line and column).
void BindPilotSection(ConfigNode& root, ParamBinder& top, Scenario& s) {
  if (!root.Has("pilot")) return;
  top.Section("pilot", s.pilot);
  if (!s.pilot.timeline.empty() && s.pilot.model.enabled) {
    throw ConfigError(root.file(), LineOfKey(root.yaml(), "pilot.model"), "pilot.model.enabled",
                      "a pilot is a timeline or a model, not both");
  }
  if (s.pilot.model.enabled) {
    // The plan is made per trial (its seed); one now checks the area holds it.
    try {
      PlanPilotFlight(s.pilot.model, s.nav.manual, s.home.position_m, s.home.yaw_deg * kRadPerDeg,
                      Rng::Stream(s.seed, "pilot"));
    } catch (const BadInput& e) {
      throw ConfigError(root.file(), LineOfKey(root.yaml(), "pilot.model"), "pilot.model", e.what());
    }
  }
  if (s.pilot.timeline.empty()) return;  // timeline: "" is no scripted pilot
  s.pilot.timeline = Relative(s, s.pilot.timeline);
  s.stick_timeline = std::make_shared<const StickTimeline>(StickTimeline::Load(s.pilot.timeline));
}

void BindControl(ConfigNode& root, Scenario& s) {
  ConfigNode control = root.Child("control");
  std::string profile = s.gain_profile;
  const auto names = nav::GainProfileNames();
  control.GetChoice("profile", profile, names);
  s.gain_profile = profile;
  s.nav.gains = nav::GainProfileByName(profile);
  ConfigNode stab = control.Child("stabiliser");
  Bind(stab, s.nav.gains.stabiliser);
  ConfigNode ap = control.Child("autopilot");
  Bind(ap, s.nav.gains.autopilot);
  ConfigNode manual = control.Child("manual");
  Bind(manual, s.nav.manual);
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
  e.mag_declination_rad = s.sensors.magnetometer.declination_deg * kRadPerDeg;
  e.mag_inclination_rad = s.sensors.magnetometer.inclination_deg * kRadPerDeg;
  s.nav.imu_rate_hz = s.sensors.imu.rate_hz;
  // The flight controller's small filters know the same of their world.
  nav::FlightControllerParams& fc = s.flight_controller;
  fc.ahrs.gravity_mps2 = s.environment.gravity_mps2;
  fc.ahrs.mag_declination_rad = e.mag_declination_rad;
  fc.height.gravity_mps2 = s.environment.gravity_mps2;
  fc.height.initial_height_m = s.nav.estimator.initial_height_m;
  fc.manual = s.nav.manual;  // one radio, one configuration of its sticks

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
    v.frontend.projection.p_BC = s.camera.params.mount.p_BC;
    v.frontend.gimbal_level = s.camera.params.mount.gimbal_level;
  }
#else
  v.enabled = false;  // no renderer, no frames (the camera task reports it)
#endif
  s.nav.gains.autopilot.yaw_rad = s.home.yaw_deg * kRadPerDeg;
}

// The faults' rules across sections; and the camera's blackout, the camera's `off` fault.
void CheckFaults(const ConfigNode& root, Scenario& s) {
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const FaultParams& f = s.faults[i];
    const std::string key = "faults[" + std::to_string(i) + "]";
    const int line = FaultLine(root, i);
    if (f.component == FaultComponent::kMotor && f.motor >= msgs::kMotorCount) {
      throw ConfigError(root.file(), line, key + ".motor",
                        "the airframe has motors 0 to " + std::to_string(msgs::kMotorCount - 1));
    }
    if (f.component == FaultComponent::kLink && !s.timing.two_computers()) {
      throw ConfigError(root.file(), line, key + ".component",
                        "a link fault needs the two computers (timing.profile pc or jetson_tx2)");
    }
    if (f.component == FaultComponent::kCamera && !s.camera.enabled) {
      throw ConfigError(root.file(), line, key + ".component", "a camera fault needs the camera (camera.enabled)");
    }
  }
  const CameraBlackout& b = s.camera.blackout;
  if (b.duration_s > 0.0) {
    FaultParams off;
    off.name = "camera.blackout";
    off.component = FaultComponent::kCamera;
    off.type = FaultType::kOff;
    off.start_s = b.start_s;
    off.duration_s = b.duration_s;
    s.faults.push_back(off);
  }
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
      {"timing.status_rate_hz", s.timing.status_rate_hz},
      {"timing.rotation_rate_hz", s.timing.rotation_rate_hz},
      {"timing.rc_forward_rate_hz", s.timing.rc_forward_rate_hz},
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
  static const char* const kSections[] = {"name",
                                          "description",
                                          "physics_rate_hz",
                                          "duration_s",
                                          "seed",
                                          "airframe",
                                          "home",
                                          "environment",
                                          "sensors",
                                          "jammer",
                                          "spoofer",
                                          "control",
                                          "estimator",
                                          "mission",
                                          "nav",
                                          "camera",
                                          "world",
                                          "record",
                                          "trials",
                                          "timing",
                                          "link",
                                          "flight_controller",
                                          "success_radius_m",
                                          "faults",
                                          "pilot"};
  for (auto it = root.yaml().begin(); it != root.yaml().end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(std::begin(kSections), std::end(kSections), key) == std::end(kSections)) {
      root.Fail(key, "unknown key");
    }
  }

  Scenario s;
  s.path = path;
  s.name = fs::path(path).stem().string();
  ParamBinder top(root);
  s.Serialize(&top);  // name, description, physics_rate_hz, duration_s, seed, success_radius_m

  BindAirframeSection(root, s);
  top.Section("home", s.home);
  top.Section("environment", s.environment);
  top.Section("sensors", s.sensors);
  ScaleSensorNoise(s.sensors, s.sensors.noise_scale, s.sensors.bias_scale);
  // Placing a jammer (center_m) or a spoofer (offset_m) turns it on unless said otherwise.
  if (root.Child("jammer").Has("center_m")) s.jammer.enabled = true;
  top.Section("jammer", s.jammer);
  s.jammer.switch_on_origin_W = s.home.position_m;
  s.spoofer.enabled = root.Child("spoofer").Has("offset_m");
  top.Section("spoofer", s.spoofer);
  BindControl(root, s);
  top.Section("estimator", s.nav.estimator);
  top.Section("mission", s.nav.mission);
  top.Section("nav", s.nav);
  BindCameraSection(root, s);
  BindWorldSection(root, s);
  top.Section("record", s.record);
  BindTimingSection(root, s);
  top.Section("link", s.link);
  top.Section("flight_controller", s.flight_controller);
  BindPilotSection(root, top, s);
  root.Skip("trials");  // Monte Carlo variations: read by tools/trials, not part of one flight
  root.Finish();
  CheckFaults(root, s);

  DeriveNavParams(s);
  CheckRates(root, s);
  return s;
}

}  // namespace boomerang::rig

#include "tools/trials/trial_sampler.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "rig/base/rng.h"
#include "rig/config/config_node.h"
#include "rig/config/render_config.h"

namespace boomerang::tools::trials {

namespace {
constexpr double kDegToRad = 0.017453292519943295;

bool Varies(const nlohmann::ordered_json& values, const char* name) { return values.contains(name); }
double Value(const nlohmann::ordered_json& values, const char* name, double fallback) {
  return values.contains(name) ? values[name].get<double>() : fallback;
}

// A path in the scenario file, which is relative to the file's folder.
std::string ScenarioRelative(const rig::Scenario& s, const std::string& file) {
  return (std::filesystem::path(s.path).parent_path() / file).lexically_normal().string();
}

// The trial's one fault, as a `faults` list of one mapping.
std::string FaultOverride(const nlohmann::ordered_json& values) {
  const std::string kind = values["fault"].get<std::string>();
  const auto dot = kind.find('.');
  const std::string component = kind.substr(0, dot);
  std::string item = "{component: " + component + ", type: " + kind.substr(dot + 1);
  const auto number = [&](const char* key, const char* name) {
    if (Varies(values, name)) item += std::string(", ") + key + ": " + ExactNumber(values[name].get<double>());
  };
  number("start_s", "fault_start_s");
  number("duration_s", "fault_duration_s");
  number("severity", "fault_severity");
  if (component == "motor") number("motor", "fault_motor");
  const bool three_axis = component == "gyro" || component == "accel" || component == "mag" || component == "gps";
  if (three_axis && Varies(values, "fault_axis")) item += ", axis: " + values["fault_axis"].get<std::string>();
  return "[" + item + "}]";
}

// East, north of a compass bearing (0 = north, 90 = east).
Eigen::Vector2d CompassUnit(double bearing_deg) {
  return {std::sin(bearing_deg * kDegToRad), std::cos(bearing_deg * kDegToRad)};
}
}  // namespace

std::string ExactNumber(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::uint64_t TrialSeed(std::uint64_t run_seed, int index) {
  return Mix64(Mix64(run_seed) ^ (0x7472696131ULL + static_cast<std::uint64_t>(index)));
}

TrialSampler::TrialSampler(TrialsParams params, rig::Scenario base)
    : params_(std::move(params)), base_(std::move(base)) {
  bool distance = false, bearing = false;
  for (const TrialVariable& v : params_.vary) {
    distance = distance || v.name == "jammer_distance_m";
    bearing = bearing || v.name == "jammer_bearing_deg";
  }
  if (bearing && !distance && !(base_.jammer.switch_on_distance_m > 0.0)) {
    throw rig::ConfigError(base_.path, 0, "trials.vary.jammer_bearing_deg",
                           "places the jammer's leg: vary jammer_distance_m too, or set jammer.switch_on_distance_m");
  }
}

SampledTrial TrialSampler::Sample(std::uint64_t run_seed, int index) const {
  SampledTrial t;
  t.index = index;
  t.seed = TrialSeed(run_seed, index);
  t.values = Draw(t.seed);
  t.overrides = Overrides(t.values);
  return t;
}

nlohmann::ordered_json TrialSampler::Draw(std::uint64_t trial_seed) const {
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const TrialVariable& v : params_.vary) {
    // One stream per variable: adding a variable never changes what the others draw.
    Rng rng = Rng::Stream(trial_seed, "trials." + v.name);
    if (v.kind == TrialVariable::Kind::kList) {
      const std::string& item = v.items[rng.UniformInt(v.items.size())];
      if (IsTextVariable(v.name)) {
        values[v.name] = item;
      } else {
        values[v.name] = std::strtod(item.c_str(), nullptr);
      }
    } else if (v.name == "fault_motor") {
      const auto span = static_cast<std::uint64_t>(v.max - v.min) + 1;
      values[v.name] = static_cast<double>(static_cast<std::uint64_t>(v.min) + rng.UniformInt(span));
    } else if (v.name == "world_seed") {
      const auto span = static_cast<std::uint64_t>(v.max - v.min) + 1;
      values[v.name] = static_cast<std::uint64_t>(v.min) + rng.UniformInt(span);
    } else {
      values[v.name] = rng.Uniform(v.min, v.max);
    }
  }
  return values;
}

std::vector<std::string> TrialSampler::Overrides(const nlohmann::ordered_json& values) const {
  std::vector<std::string> o;
  const auto set = [&](const std::string& key, const std::string& value) { o.push_back(key + "=" + value); };
  const auto number = [&](const std::string& key, const char* name) {
    if (Varies(values, name)) set(key, ExactNumber(values[name].get<double>()));
  };
  number("environment.wind.speed_mps", "wind_speed_mps");
  number("environment.wind.direction_from_deg", "wind_direction_deg");
  if (Varies(values, "gust_w20_mps")) {
    set("environment.turbulence.enabled", "true");
    number("environment.turbulence.w20_mps", "gust_w20_mps");
  }

  // The route: the scenario's, or a straight leg out through the jammer's meeting point;
  // then turned about home and flown at the cruise altitude.
  const bool jam_placed = Varies(values, "jammer_distance_m") || Varies(values, "jammer_bearing_deg");
  const bool route_changed = jam_placed || Varies(values, "cruise_altitude_m") || Varies(values, "route_rotation_deg");
  if (route_changed) {
    std::vector<Eigen::Vector3d> route;
    for (const nav::Waypoint& w : base_.nav.mission.route) route.push_back(w.p_W);
    const double base_height = route.empty() ? base_.nav.mission.takeoff_height_m : route.back().z();
    if (jam_placed) {
      const Eigen::Vector2d last = route.empty() ? Eigen::Vector2d(0, 1) : route.back().head<2>();
      const double base_bearing = std::atan2(last.x(), last.y()) / kDegToRad;
      const double d = Value(values, "jammer_distance_m", base_.jammer.switch_on_distance_m);
      const double bearing = Value(values, "jammer_bearing_deg", base_bearing);
      const Eigen::Vector2d end = (d + params_.route_beyond_jammer_m) * CompassUnit(bearing);
      route = {Eigen::Vector3d(end.x(), end.y(), base_height)};
      set("jammer.enabled", "true");
      set("jammer.switch_on_distance_m", ExactNumber(d));
    }
    if (Varies(values, "route_rotation_deg")) {
      const double a = -values["route_rotation_deg"].get<double>() * kDegToRad;  // clockwise
      const double c = std::cos(a), s = std::sin(a);
      for (Eigen::Vector3d& p : route) p.head<2>() = Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    }
    if (Varies(values, "cruise_altitude_m")) {
      const double h = values["cruise_altitude_m"].get<double>();
      for (Eigen::Vector3d& p : route) p.z() = h;
      set("mission.takeoff_height_m", ExactNumber(h));
    }
    std::string yaml = "[";
    for (std::size_t i = 0; i < route.size(); ++i) {
      const double hold = (!jam_placed && i < base_.nav.mission.route.size()) ? base_.nav.mission.route[i].hold_s : 0.0;
      yaml += std::string(i ? ", " : "") + "{position_m: [" + ExactNumber(route[i].x()) + ", " +
              ExactNumber(route[i].y()) + ", " + ExactNumber(route[i].z()) + "]" +
              (hold > 0.0 ? ", hold_s: " + ExactNumber(hold) : "") + "}";
    }
    set("mission.route", yaml + "]");
  }

  number("sensors.noise_scale", "sensor_noise_scale");
  number("sensors.bias_scale", "sensor_bias_scale");
  if (Varies(values, "camera_focal_error")) {
    set("camera.calibration_error.focal_scale", ExactNumber(1.0 + values["camera_focal_error"].get<double>()));
  }
  if (Varies(values, "camera_cx_error_px") || Varies(values, "camera_cy_error_px")) {
    set("camera.calibration_error.principal_point_px", "[" + ExactNumber(Value(values, "camera_cx_error_px", 0.0)) +
                                                           ", " +
                                                           ExactNumber(Value(values, "camera_cy_error_px", 0.0)) + "]");
  }
  number("camera.exposure_gain", "brightness");
  number("camera.contrast", "contrast");
  number("timing.compute_scale", "compute_scale");
  number("link.baud", "link_baud");
  number("link.loss_rate", "link_loss_rate");
  number("timing.compute.camera_latency_s", "camera_latency_s");
  number("pilot.model.path_length_m", "pilot_path_length_m");
  number("pilot.model.turniness", "pilot_turniness");
  number("pilot.model.speed_mps", "pilot_speed_mps");
  number("pilot.model.altitude_min_m", "pilot_altitude_min_m");
  number("pilot.model.altitude_max_m", "pilot_altitude_max_m");
  if (Varies(values, "fault")) set("faults", FaultOverride(values));
  if (Varies(values, "world") || Varies(values, "world_seed")) {
    const std::string file = Varies(values, "world") ? values["world"].get<std::string>() : std::string();
    // The seed only means something to a generated world; an orthophoto keeps its file.
    const bool generated = file.empty() || rig::LoadWorldParams(ScenarioRelative(base_, file)).type ==
                                               render::WorldParams::Type::kGenerated;
    if (Varies(values, "world_seed") && generated) {
      const std::string seed = std::to_string(values["world_seed"].get<std::uint64_t>());
      // Without a world list: the scenario's own generated world (file names in overrides
      // are relative to the scenario's folder, like those in the file).
      std::string generated_file = file;
      if (generated_file.empty()) {
        generated_file = base_.world.type == render::WorldParams::Type::kGenerated
                             ? std::filesystem::path(base_.world_file)
                                   .lexically_relative(std::filesystem::path(base_.path).parent_path())
                                   .generic_string()
                             : std::string("../worlds/generated.yaml");
      }
      set("world", "{file: " + generated_file + ", seed: " + seed + "}");
    } else if (!file.empty()) {
      set("world", file);
    }
  }
  return o;
}

}  // namespace boomerang::tools::trials

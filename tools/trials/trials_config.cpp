#include "tools/trials/trials_config.h"

#include <algorithm>
#include <cmath>

#include "rig/base/msgs/control.h"
#include "rig/config/config_node.h"
#include "rig/config/scenario_keys.h"
#include "rig/faults/fault_params.h"

namespace boomerang::tools::trials {

const std::vector<std::string>& TrialVariableNames() {
  static const std::vector<std::string> names = {"wind_speed_mps",      "wind_direction_deg", "gust_w20_mps",
                                                 "jammer_distance_m",   "jammer_bearing_deg", "cruise_altitude_m",
                                                 "route_rotation_deg",  "sensor_noise_scale", "sensor_bias_scale",
                                                 "camera_focal_error",  "camera_cx_error_px", "camera_cy_error_px",
                                                 "brightness",          "contrast",           "world",
                                                 "world_seed",          "compute_scale",      "link_baud",
                                                 "link_loss_rate",      "camera_latency_s",   "fault",
                                                 "fault_motor",         "fault_axis",         "fault_start_s",
                                                 "fault_duration_s",    "fault_severity",     "pilot_path_length_m",
                                                 "pilot_turniness",     "pilot_speed_mps",    "pilot_altitude_min_m",
                                                 "pilot_altitude_max_m"};
  return names;
}

bool IsTextVariable(const std::string& name) { return name == "world" || name == "fault" || name == "fault_axis"; }

namespace {

// The scenario key a variable sets as it is; its values are that key's, from the key's
// parameter list. The other variables shape several keys, and their ranges are their own.
const char* KeyOf(const std::string& name) {
  if (name == "wind_speed_mps") return "environment.wind.speed_mps";
  if (name == "gust_w20_mps") return "environment.turbulence.w20_mps";
  if (name == "sensor_noise_scale") return "sensors.noise_scale";
  if (name == "sensor_bias_scale") return "sensors.bias_scale";
  if (name == "camera_cx_error_px" || name == "camera_cy_error_px")
    return "camera.calibration_error.principal_point_px";
  if (name == "brightness") return "camera.exposure_gain";
  if (name == "contrast") return "camera.contrast";
  // The two-computer timing (timing.md): meaningful with timing.profile pc or jetson_tx2.
  if (name == "compute_scale") return "timing.compute_scale";
  if (name == "link_baud") return "link.baud";
  if (name == "link_loss_rate") return "link.loss_rate";
  if (name == "camera_latency_s") return "timing.compute.camera_latency_s";
  // The synthetic pilot (pilot.md): meaningful with pilot.model.enabled.
  if (name == "pilot_path_length_m") return "pilot.model.path_length_m";
  if (name == "pilot_turniness") return "pilot.model.turniness";
  if (name == "pilot_speed_mps") return "pilot.model.speed_mps";
  if (name == "pilot_altitude_min_m") return "pilot.model.altitude_min_m";
  if (name == "pilot_altitude_max_m") return "pilot.model.altitude_max_m";
  return nullptr;
}

// Values each variable may take: what the scenario keys it sets accept.
Range RangeOf(const std::string& name) {
  if (const char* key = KeyOf(name)) return *rig::ScenarioKeyRange(key);
  if (name == "wind_direction_deg" || name == "jammer_bearing_deg" || name == "route_rotation_deg") {
    return Range::Between(-360, 360);
  }
  if (name == "jammer_distance_m") return Range::Between(1, 1e5);
  if (name == "cruise_altitude_m") return Range::Between(5, 2000);
  // focal_scale = 1 + error, in the key's [0.5, 2].
  if (name == "camera_focal_error") {
    const Range r = *rig::ScenarioKeyRange("camera.calibration_error.focal_scale");
    return Range::Between(r.min - 1.0, r.max - 1.0);
  }
  if (name == "world_seed") return Range::Between(0, 9.0e15);  // whole numbers a double holds exactly
  if (name == "fault_motor") return Range::Between(0, msgs::kMotorCount - 1);
  if (name == "fault_start_s") return Range::Between(0, 1e9);
  if (name == "fault_duration_s") return Range::Positive();
  if (name == "fault_severity") return Range::Between(0, 1);
  return {};
}

// A `fault` item: component.type, a pair the fault table has.
void CheckFaultKind(rig::ConfigNode& n, const std::string& item) {
  const auto dot = item.find('.');
  const auto component = ValueOf(rig::kFaultComponentNames, item.substr(0, dot));
  const auto type = dot == std::string::npos ? std::nullopt : ValueOf(rig::kFaultTypeNames, item.substr(dot + 1));
  if (!component || !type || !rig::FaultTypeApplies(*component, *type)) {
    n.Fail("list", "'" + item + "' is not a fault: component.type as in docs/faults.md (gyro.bias, motor.thrust_loss)");
  }
}

TrialVariable BindVariable(rig::ConfigNode& vary, const std::string& name) {
  rig::ConfigNode n = vary.Child(name);
  TrialVariable v;
  v.name = name;
  const bool range = n.Has("range"), list = n.Has("list");
  if (range == list) n.Fail("", "give either range: [min, max] or list: [...]");
  if (range) {
    if (IsTextVariable(name)) n.Fail("range", name + " takes a list");
    std::vector<double> r;
    n.Get("range", r, RangeOf(name));
    if (r.size() != 2) n.Fail("range", "expected [min, max]");
    if (!(r[0] <= r[1])) n.Fail("range", "min must not exceed max");
    if ((name == "world_seed" || name == "fault_motor") && (r[0] != std::floor(r[0]) || r[1] != std::floor(r[1]))) {
      n.Fail("range", name + " takes whole numbers");
    }
    v.kind = TrialVariable::Kind::kRange;
    v.min = r[0];
    v.max = r[1];
  } else {
    v.kind = TrialVariable::Kind::kList;
    const YAML::Node items = n.yaml()["list"];
    if (!items.IsSequence() || items.size() == 0) n.Fail("list", "expected a non-empty list");
    for (const YAML::Node& item : items) {
      if (!item.IsScalar()) n.Fail("list", "list items must be scalars");
      v.items.push_back(item.Scalar());
    }
    if (!IsTextVariable(name)) {  // numeric lists: check each value like a range end
      std::vector<double> values;
      n.Get("list", values, RangeOf(name));
    } else {
      for (const std::string& item : v.items) {
        if (name == "fault") CheckFaultKind(n, item);
        if (name == "fault_axis" && !ValueOf(rig::kFaultAxisNames, item)) {
          n.Fail("list", "'" + item + "' is not an axis: all, x, y or z");
        }
      }
      n.Skip("list");
    }
  }
  n.Finish();
  return v;
}

}  // namespace

TrialsParams LoadTrialsParams(const std::string& scenario_path, const std::vector<std::string>& overrides) {
  rig::ConfigNode root = rig::ConfigNode::LoadFile(scenario_path);
  for (const auto& o : overrides) root.ApplyOverride(o);
  TrialsParams p;
  rig::ConfigNode t = root.Child("trials");
  t.Get("route_beyond_jammer_m", p.route_beyond_jammer_m, Range::NonNegative());
  t.Get("wall_timeout_s", p.wall_timeout_s, Range::NonNegative());
  t.Get("report_parameter", p.report_parameter);
  rig::ConfigNode vary = t.Child("vary");
  const std::vector<std::string>& names = TrialVariableNames();
  if (vary.yaml().IsMap()) {
    for (auto it = vary.yaml().begin(); it != vary.yaml().end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::find(names.begin(), names.end(), key) == names.end()) vary.Fail(key, "not a trial variable");
    }
  }
  for (const std::string& name : names) {
    if (vary.Has(name)) p.vary.push_back(BindVariable(vary, name));
  }
  vary.Finish();
  if (!p.report_parameter.empty()) {
    const bool varied =
        std::any_of(p.vary.begin(), p.vary.end(), [&](const TrialVariable& v) { return v.name == p.report_parameter; });
    if (!varied || IsTextVariable(p.report_parameter))
      t.Fail("report_parameter", "must name a varied numeric variable");
  }
  t.Finish();
  return p;
}

}  // namespace boomerang::tools::trials

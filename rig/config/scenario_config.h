#pragma once
// Reads a scenario YAML file (with --set overrides) into a Scenario. Every error is a
// ConfigError naming the file, the line and the dotted key.
#include <string>
#include <vector>

#include "rig/config/config_node.h"
#include "rig/scenario.h"

namespace boomerang::rig {

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

// The pieces, for files that hold one component (airframes) and for tests.
void BindAirframe(ConfigNode& node, physics::AirframeParams& p);
void BindEnvironment(ConfigNode& node, physics::EnvironmentParams& p);
void BindSensors(ConfigNode& node, SensorSuiteParams& p);
// Multiplies every white-noise figure by noise_scale and every bias, offset and drift
// figure by bias_scale (the `sensors.noise_scale` / `sensors.bias_scale` keys).
void ScaleSensorNoise(SensorSuiteParams& p, double noise_scale, double bias_scale);
void BindJammer(ConfigNode& node, physics::JammerParams& p);
void BindSpoofer(ConfigNode& node, physics::GpsSpooferParams& p);
void BindPid(ConfigNode& node, nav::PidParams& p);
void BindStabiliser(ConfigNode& node, nav::StabiliserParams& p);
void BindAutopilot(ConfigNode& node, nav::PtpAutopilotParams& p);
void BindEstimator(ConfigNode& node, nav::EstimatorParams& p);
void BindMission(ConfigNode& node, nav::MissionParams& p);
void BindVisualNavigation(ConfigNode& node, nav::VisualNavigationParams& p);

}  // namespace boomerang::rig

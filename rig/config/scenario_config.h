#pragma once
// Reads a scenario YAML file (with --set overrides) into a Scenario, each section along
// its params' list (rig/base/params.h). Every error is a ConfigError naming the file, the
// line and the dotted key.
#include <string>
#include <vector>

#include "rig/config/config_node.h"
#include "rig/scenario.h"

namespace boomerang::rig {

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Multiplies every white-noise figure by noise_scale and every bias, offset and drift
// figure by bias_scale (the `sensors.noise_scale` / `sensors.bias_scale` keys).
void ScaleSensorNoise(SensorSuiteParams& p, double noise_scale, double bias_scale);

}  // namespace boomerang::rig

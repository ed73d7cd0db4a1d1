#pragma once
// Reads the `trials:` section of a scenario file (after the same --set overrides as the
// scenario). Strict like every scenario key: an unknown variable, a reversed range or a
// wrong type is a ConfigError naming the file, the line and the key.
//
//   trials:
//     success_radius_m: 5
//     vary:
//       wind_speed_mps: {range: [0, 8]}
//       world: {list: [../worlds/autzen.yaml, ../worlds/generated.yaml]}
#include <string>
#include <vector>

#include "tools/trials/trials_params.h"

namespace boomerang::tools::trials {

// A scenario without a `trials:` section gives the defaults (nothing varies but the seed).
TrialsParams LoadTrialsParams(const std::string& scenario_path, const std::vector<std::string>& overrides = {});

}  // namespace boomerang::tools::trials

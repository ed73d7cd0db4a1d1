#pragma once
// The camera flights' golden state hashes, data/golden/camera_state_hashes.json:
// { backend: { scenario: {seed, state_hash, outcome} } }. They are keyed by the EGL
// backend string because a software rasteriser on another CPU (another SIMD width, another
// LLVM) may round a pixel differently, and one pixel moves a feature. Only
// tools/update-golden.sh writes the file, in a commit that says why.
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace boomerang::testing {

inline nlohmann::json LoadCameraGoldens() {
  std::ifstream in(std::string(BOOMERANG_SOURCE_DIR) + "/data/golden/camera_state_hashes.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

// The scenarios every pinned backend pins (the Autzen ones need the data pack).
inline const char* const kCameraGoldenScenarios[] = {"return_home_generated",     "no_gps_from_start",
                                                     "return_home_autzen",        "return_home_spoofed",
                                                     "return_home_autzen_jetson", "manual_fig1_autzen"};
inline bool NeedsAutzen(const std::string& scenario) {
  return scenario.find("autzen") != std::string::npos || scenario == "return_home_spoofed";
}

}  // namespace boomerang::testing

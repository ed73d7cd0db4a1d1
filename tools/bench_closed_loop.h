#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace boomerang::tools {

struct BenchClosedLoopOptions {
  std::string scenario = "data/scenarios/return_home_autzen.yaml";
  std::vector<double> camera_rates_hz = {10.0, 20.0};
  std::uint64_t seed = 1;
};

// `boomerang bench closed-loop`: the real-time factor of the whole return-home mission
// (physics, sensors, rendering, the nav's vision and control) at each camera rate, and,
// in the same run, its floor: bare Bullet stepping for the same ticks + bare frame
// rendering (one textured quad of the same orthophoto, read back) + OpenCV ORB on those
// frames, at 10 Hz along the flown track; and the ratio of the two.
nlohmann::json RunBenchClosedLoop(const BenchClosedLoopOptions& options);

}  // namespace boomerang::tools

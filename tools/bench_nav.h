#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace boomerang::tools {

struct BenchNavOptions {
  std::string scenario = "data/scenarios/return_home_autzen.yaml";  // camera, world and nav params
  int frames = 150;                                                 // frames per pass along the route
  int repeats = 3;  // timed passes; the median frame time of each stage counts
};

// `boomerang bench nav`: the per-frame time of each stage of the nav's vision pipeline
// (undistort, detect, project, match, RANSAC, filter) on rendered frames of the
// scenario's world: a map is built along the route's first leg with true poses, then
// the same frames are localised with a predicted pose that is 3 m and 1 degree off.
nlohmann::json RunBenchNav(const BenchNavOptions& options);

}  // namespace boomerang::tools

#pragma once
// `boomerang bench render`: renderer speed in frames per second, read-back included,
// on the backend in use, against a bare baseline (one textured quad of the same texture,
// the same size, read back the same way) on the Autzen orthophoto with distortion on;
// the generated world measured beside it. Wall-clock timing: for benchmarks only.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace boomerang::tools {

struct BenchRenderOptions {
  int frames = 200;           // timed frames per round and case. >= 1
  int rounds = 5;             // rounds, interleaving the cases; the median round counts. >= 1
  int warmup_frames = 20;     // untimed frames first
  double altitude_m = 120.0;  // flight height over the ground of the headline case. > 0
  // Also measure the orthophoto at these heights (with frames/2 per round): the ratio
  // depends on whether the baseline quad magnifies (bilinear) or minifies (trilinear).
  std::vector<double> sweep_altitudes_m = {60.0, 200.0, 300.0};
  std::string orthophoto_world = "autzen";    // world YAML or name
  std::string generated_world = "generated";  // world YAML or name; "" skips it
  std::string camera;                         // camera YAML; empty = the built-in IMX219 640x480
};

// Throws InputError / ConfigError for bad worlds or camera files (exit 2 in the CLI); an
// orthophoto that is not installed is reported in the JSON ("available": false), not thrown.
nlohmann::json RunBenchRender(const BenchRenderOptions& options);

}  // namespace boomerang::tools

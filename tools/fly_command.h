#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace boomerang::tools {

struct FlyOptions {
  std::string scenario;
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool video = false;   // write DIR/camera.mp4 (or .avi)
  std::string map_in;   // start the nav with this ground map (GridMap file)
  std::string map_out;  // save the nav's ground map here at the end
  // Live flying (docs/pilot.md): pace sim time to the wall clock (the outputs are those of
  // the same sticks played back), and fly the sticks of a gamepad (/dev/input/js*, or a
  // recorded stream of its events), writing what was flown as DIR/pilot.csv.
  bool realtime = false;
  std::string gamepad;
};

// `boomerang fly`: runs one trial and writes its outputs. Returns the exit code.
int RunFly(const FlyOptions& options);

}  // namespace boomerang::tools

#pragma once
#include <string>

namespace boomerang::tools {

struct BenchPhysicsOptions {
  std::string scenario = "data/scenarios/hover.yaml";
  double sim_seconds = 60.0;  // timed sim seconds per measurement, > 0
  int repeats = 3;            // measurements; the best is reported, >= 1
  // Sim seconds the full loop flies before its clock starts (rest, arming, take-off and
  // the climb to the hold height), timed on their own. >= 0. The floors are in free
  // flight, so the headline compares like with like: the loop in hovering flight.
  double warmup_seconds = 10.0;
};

// `boomerang bench physics`: the real-time factor of the whole physics + sensors +
// control loop (no camera) on one core, and in the same run bare Bullet stepping one
// rigid body at the same rate, and their ratio. Prints JSON.
int RunBenchPhysics(const BenchPhysicsOptions& options);

}  // namespace boomerang::tools

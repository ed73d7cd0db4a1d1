#include "tools/fly_command.h"

#include <cstdio>
#include <filesystem>

#include "rig/config/scenario_config.h"
#include "rig/flight_outputs.h"
#include "rig/trial.h"

namespace boomerang::tools {

int RunFly(const FlyOptions& o) {
  const rig::Scenario scenario = rig::LoadScenario(o.scenario, o.overrides);
  const std::uint64_t seed = o.seed.value_or(scenario.seed);
  rig::TrialOptions options;
  options.map_in = o.map_in;
  options.map_out = o.map_out;
  if (o.video) {
    std::filesystem::create_directories(o.out_dir);
    options.video_path = o.out_dir + "/camera.mp4";
  }
  rig::Trial trial(scenario, seed, options);
  const rig::TrialResult result = trial.Run();
  rig::WriteFlightOutputs(o.out_dir, scenario, result);
  if (!o.quiet) {
    std::printf("%s seed %llu: %s after %.2f s (%s), home error %.2f m, state_hash %s\n", result.scenario.c_str(),
                static_cast<unsigned long long>(seed), result.outcome.c_str(), result.sim_time_s,
                result.outcome_reason.c_str(), result.home_error_m, result.state_hash.c_str());
  }
  return 0;
}

}  // namespace boomerang::tools

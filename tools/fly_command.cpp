#include "tools/fly_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "rig/config/scenario_config.h"
#include "rig/flight_outputs.h"
#include "rig/pilot/gamepad.h"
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
  std::shared_ptr<rig::GamepadPilot> gamepad;
  if (!o.gamepad.empty()) {
    gamepad = rig::GamepadPilot::Open(o.gamepad);
    options.transmitter = gamepad;
  }
  rig::Trial trial(scenario, seed, options);
  if (o.realtime || (gamepad && gamepad->live())) {  // a hand on a device needs the wall clock
    // Sim time never runs ahead of the wall clock (checked every 10 ms of sim time); a
    // slow machine simply runs slower. What is simulated does not depend on it.
    const auto start = std::chrono::steady_clock::now();
    msgs::TimeNs paced = 0;
    while (trial.Step()) {
      if (trial.now() - paced < 10'000'000) continue;
      paced = trial.now();
      std::this_thread::sleep_until(start + std::chrono::nanoseconds(paced));
    }
  } else {
    while (trial.Step()) {
    }
  }
  rig::TrialResult result = trial.Finish();
  if (gamepad) result.pilot_rows = gamepad->flown();
  rig::WriteFlightOutputs(o.out_dir, scenario, result);
  if (!o.quiet) {
    std::printf("%s seed %llu: %s after %.2f s (%s), home error %.2f m, state_hash %s\n", result.scenario.c_str(),
                static_cast<unsigned long long>(seed), result.outcome.c_str(), result.sim_time_s,
                result.outcome_reason.c_str(), result.home_error_m, result.state_hash.c_str());
  }
  return 0;
}

}  // namespace boomerang::tools

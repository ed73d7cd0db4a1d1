#include "tools/bench_physics.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "physics/bare_bullet.h"
#include "physics/world.h"
#include "rig/config/scenario_config.h"
#include "rig/trial.h"

namespace boomerang::tools {

namespace {
// Wall time and this thread's CPU time: benchmarks only, never the sim path. On a shared
// machine the CPU time leaves out the time other processes held the core, so it is the
// steadier of the two; on an idle one they agree.
double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The best (shortest) of several timed runs of one loop, wall and CPU.
struct Best {
  double wall_s = 1e300;
  double cpu_s = 1e300;
  std::int64_t steps = 0;
  template <class F>
  void Time(F&& run) {
    const double w0 = WallSeconds(), c0 = CpuSeconds();
    const std::int64_t n = run();
    const double cpu = CpuSeconds() - c0, wall = WallSeconds() - w0;
    wall_s = std::min(wall_s, wall);
    cpu_s = std::min(cpu_s, cpu);
    steps = n;
  }
  double us() const { return wall_s / static_cast<double>(steps) * 1e6; }
  double cpu_us() const { return cpu_s / static_cast<double>(steps) * 1e6; }
};

// A flying drone's attitude loops keep it turning a little; this is a gentle turn.
const Eigen::Vector3d kTurningFloorRate_W(0.05, -0.03, 0.02);  // rad/s, |w| = 0.062
}  // namespace

int RunBenchPhysics(const BenchPhysicsOptions& o) {
  rig::Scenario scenario = rig::LoadScenario(o.scenario);
  scenario.duration_s = o.warmup_seconds + o.sim_seconds + 1.0;
  // The mission must keep flying for the whole measurement: one long hold.
  scenario.nav.mission.route = {{Eigen::Vector3d(0, 0, scenario.nav.mission.takeoff_height_m), 1e9}};
  const double dt = 1.0 / scenario.physics_rate_hz;
  const auto steps = static_cast<std::int64_t>(o.sim_seconds * scenario.physics_rate_hz);
  const auto warmup_steps = static_cast<std::int64_t>(o.warmup_seconds * scenario.physics_rate_hz);
  const Eigen::Vector3d bare_start(0.0, 0.0, 1.0e6);  // BareBulletWorld's default: falling clear of the ground

  Best bare, turning, world_only, warmup, full;
  std::string outcome;
  for (int r = 0; r < o.repeats; ++r) {
    // Interleaved, so drift in machine load hits all alike.
    bare.Time([&] {
      physics::BareBulletWorld b(scenario.airframe, scenario.environment, dt);
      for (std::int64_t i = 0; i < steps; ++i) b.Step();
      return steps;
    });
    turning.Time([&] {
      physics::BareBulletWorld b(scenario.airframe, scenario.environment, dt, bare_start, 0.0, kTurningFloorRate_W);
      for (std::int64_t i = 0; i < steps; ++i) b.Step();
      return steps;
    });
    // The airframe alone: World::Step (motors at hover power, drag, wind, turbulence), no
    // sensors, no nav. Separates the physics' own cost from the rest.
    world_only.Time([&] {
      physics::World world(scenario.airframe, scenario.environment, dt, Rng::Stream(scenario.seed, "turbulence"),
                           Eigen::Vector3d(0, 0, 1000.0));
      const double hover = physics::HoverPower(scenario.airframe, scenario.environment.gravity_mps2);
      const std::array<double, msgs::kMotorCount> power{hover, hover, hover, hover};
      for (std::int64_t i = 0; i < steps; ++i) world.Step(power);
      return steps;
    });
    {
      rig::TrialOptions opt;
      opt.record_trajectory = false;
      rig::Trial trial(scenario, scenario.seed, opt);
      // Rest, arming, take-off and climb: ground contact costs Bullet's solver several
      // times a free-flight step, which the floors never pay. Timed, but on their own;
      // the headline is the loop in hovering flight, like for like with the floors.
      warmup.Time([&] {
        std::int64_t n = 0;
        while (n < warmup_steps && trial.Step()) ++n;
        return n;
      });
      full.Time([&] {
        std::int64_t n = 0;
        while (n < steps && trial.Step()) ++n;
        return n;
      });
      outcome = trial.Finish().outcome;
    }
  }
  auto figures = [&](const Best& b) {
    return nlohmann::json{{"us_per_step", b.us()},
                          {"real_time_factor", dt * 1e6 / b.us()},
                          {"cpu_us_per_step", b.cpu_us()},
                          {"steps", b.steps}};
  };
  nlohmann::json j;
  j["benchmark"] = "physics";
  j["scenario"] = scenario.name;
  j["physics_rate_hz"] = scenario.physics_rate_hz;
  j["sim_seconds"] = o.sim_seconds;
  j["warmup_seconds"] = o.warmup_seconds;
  j["repeats"] = o.repeats;
  j["timing"] = "best of repeats; us_per_step is wall time, cpu_us_per_step this thread's CPU time";
  j["full_loop"] = figures(full);
  j["full_loop"]["outcome_at_stop"] = outcome;
  j["full_loop"]["what"] = "rig::Trial::Step in hovering flight, after the warm-up";
  if (warmup.steps > 0) {
    j["warmup"] = figures(warmup);
    j["warmup"]["what"] = "the same trial's first ticks: rest on the ground, arming, take-off, climb";
  }
  j["bare_bullet"] = figures(bare);
  j["bare_bullet"]["what"] = "one box body falling freely in the same Bullet world, not turning";
  j["bare_bullet_turning"] = figures(turning);
  j["bare_bullet_turning"]["what"] =
      "the same, turning at 0.062 rad/s: Bullet's own cost of a rotating body (sin, cos in its integrator)";
  j["world_only"] = figures(world_only);
  j["world_only"]["ratio_to_bare"] = world_only.us() / bare.us();
  j["world_only"]["what"] = "physics::World::Step alone: motors, drag, wind, turbulence, Bullet; no sensors, no nav";
  j["overhead_ratio"] = full.us() / bare.us();
  j["overhead_ratio_cpu"] = full.cpu_us() / bare.cpu_us();
  j["overhead_ratio_vs_turning_floor"] = full.us() / turning.us();
  j["targets"] = {{"overhead_ratio_max", 1.5}, {"real_time_factor_min", 800}};
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}

}  // namespace boomerang::tools

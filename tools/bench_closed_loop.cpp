#include "tools/bench_closed_loop.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "physics/bare_bullet.h"
#include "render/bare_quad.h"
#include "render/camera_model.h"
#include "render/world.h"
#include "rig/config/scenario_config.h"
#include "rig/trial.h"

namespace boomerang::tools {

namespace {
using Clock = std::chrono::steady_clock;  // wall time: benchmarks only, never the sim path

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

nlohmann::json RunBenchClosedLoop(const BenchClosedLoopOptions& o) {
  const rig::Scenario base = rig::LoadScenario(o.scenario);
  if (!base.camera.enabled) throw std::invalid_argument("bench closed-loop: " + o.scenario + " has no camera");
  if (base.world.type != render::WorldParams::Type::kOrthophoto) {
    throw std::invalid_argument("bench closed-loop: the floor's bare quad needs an orthophoto world; " + o.scenario +
                                " flies a generated one");
  }
  nlohmann::json j;
  j["benchmark"] = "closed-loop";
  j["scenario"] = o.scenario;
  j["seed"] = o.seed;

  // The mission at each camera rate.
  std::vector<rig::TrajectoryRow> track;
  double wall_10hz = 0.0, sim_10hz = 0.0;
  std::int64_t ticks_10hz = 0;
  nlohmann::json runs = nlohmann::json::array();
  for (double rate : o.camera_rates_hz) {
    rig::Scenario s = base;
    s.camera.params.rate_hz = rate;
    s.nav.vision.camera_rate_hz = rate;
    rig::TrialOptions options;
    options.record_trajectory = track.empty();
    rig::Trial trial(s, o.seed, options);
    const auto t0 = Clock::now();
    const rig::TrialResult r = trial.Run();
    const double wall = Seconds(t0, Clock::now());
    runs.push_back({{"camera_rate_hz", rate},
                    {"sim_s", r.sim_time_s},
                    {"wall_s", wall},
                    {"real_time_factor", r.sim_time_s / wall},
                    {"frames", r.camera_frames},
                    {"outcome", r.outcome},
                    {"home_error_m", r.home_error_m}});
    if (track.empty()) track = r.trajectory;
    if (rate == 10.0) {
      wall_10hz = wall;
      sim_10hz = r.sim_time_s;
      ticks_10hz = r.ticks;
    }
  }
  j["runs"] = runs;

  // The floor, for the 10 Hz mission: its ticks of bare Bullet, its frames of bare
  // rendering and ORB along the flown track.
  if (wall_10hz > 0.0) {
    const double dt = 1.0 / base.physics_rate_hz;
    physics::BareBulletWorld bare(base.airframe, base.environment, dt);
    const auto b0 = Clock::now();
    for (std::int64_t i = 0; i < ticks_10hz; ++i) bare.Step();
    const double bullet_s = Seconds(b0, Clock::now());

    const render::CameraModel model(base.camera.params);
    render::BareQuad quad(render::World::Load(base.world), model.width(), model.height(), base.camera.params.mono);
    cv::Ptr<cv::ORB> orb = cv::ORB::create(500);
    cv::Mat frame, grey, descriptors;
    std::vector<cv::KeyPoint> keypoints;
    double render_s = 0.0, orb_s = 0.0;
    std::int64_t frames = 0;
    const std::size_t every =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(base.record.rate_hz / 10.0)));
    for (std::size_t i = 0; i < track.size(); i += every) {
      const rig::TrajectoryRow& row = track[i];
      const double mpp = std::max(row.z, 1.0) / model.fx();
      const auto a = Clock::now();
      quad.Render(row.x, row.y, mpp, frame);
      const auto b = Clock::now();
      if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      else grey = frame;
      keypoints.clear();
      orb->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
      const auto c = Clock::now();
      render_s += Seconds(a, b);
      orb_s += Seconds(b, c);
      ++frames;
    }
    const double floor_s = bullet_s + render_s + orb_s;
    j["floor"] = {{"bare_bullet_s", bullet_s},
                  {"bare_render_s", render_s},
                  {"orb_s", orb_s},
                  {"frames", frames},
                  {"ticks", ticks_10hz},
                  {"wall_s", floor_s},
                  {"real_time_factor", sim_10hz / floor_s}};
    j["ratio_to_floor_10hz"] = wall_10hz / floor_s;
    j["real_time_factor_10hz"] = sim_10hz / wall_10hz;
    j["targets"] = {{"real_time_factor_10hz_min", 12.0}, {"ratio_to_floor_max", 1.5}};
  }
  return j;
}

}  // namespace boomerang::tools

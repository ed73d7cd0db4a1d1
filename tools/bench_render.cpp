#include "tools/bench_render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <functional>
#include <vector>

#include "render/bare_quad.h"
#include "render/data_path.h"
#include "render/input_error.h"
#include "render/renderer.h"
#include "rig/config/render_config.h"

namespace boomerang::tools {

namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<const render::World> LoadWorld(const std::string& arg) {
  const std::string path = render::ResolveWorldArgument(arg);
  const std::string ext = std::filesystem::path(path).extension().string();
  render::WorldParams params;
  if (ext == ".yaml" || ext == ".yml") {
    params = rig::LoadWorldParams(path);
  } else {
    params.type = render::WorldParams::Type::kOrthophoto;
    params.orthophoto.image = path;
  }
  return render::World::Load(params);
}

// A slow circle over the world's centre (radius a quarter of its smaller side, at most
// 200 m), yaw turning with it: every frame a new view.
render::Scene FramePose(const render::CameraModel& camera, const render::World& world, double altitude, int i,
                        Eigen::Vector2d* centre_xy) {
  const Eigen::Vector2d mid = 0.5 * (world.extent_min() + world.extent_max());
  const Eigen::Vector2d size = world.extent_max() - world.extent_min();
  const double radius = std::min(200.0, 0.25 * std::min(size.x(), size.y()));
  const double a = 0.01 * i;
  const Eigen::Vector2d p = mid + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  if (centre_xy) *centre_xy = p;
  render::Scene scene;
  scene.X_WC.push_back(camera.CameraPose(render::PoseFromXyzRpy(p.x(), p.y(), altitude, 0.0, 0.0, a + 1.5707963)));
  scene.distortion = true;
  return scene;
}

// CPU time of the whole process (all of llvmpipe's threads), ms: steadier than wall time
// on a loaded machine.
double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Timing {
  std::vector<double> round_ms;      // wall: mean ms per frame of each round
  std::vector<double> round_cpu_ms;  // process CPU ms per frame of each round
  nlohmann::json Json() const {
    std::vector<double> s = round_ms;
    std::sort(s.begin(), s.end());
    std::vector<double> c = round_cpu_ms;
    std::sort(c.begin(), c.end());
    const double median = s[s.size() / 2];
    return {{"ms_per_frame", median},
            {"fps", 1000.0 / median},
            {"best_round_ms", s.front()},
            {"cpu_ms_per_frame", c[c.size() / 2]},
            {"rounds_ms", round_ms}};
  }
  double median() const {
    std::vector<double> s = round_ms;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

// Runs `frame(i)` for `frames` frames; adds the mean wall and CPU ms per frame to `t`.
void TimeRound(const std::function<void(int)>& frame, int frames, int offset, Timing& t) {
  const double cpu0 = ProcessCpuMs();
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) frame(offset + i);
  t.round_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / frames);
  t.round_cpu_ms.push_back((ProcessCpuMs() - cpu0) / frames);
}

}  // namespace

nlohmann::json RunBenchRender(const BenchRenderOptions& options) {
  if (options.frames < 1 || options.rounds < 1 || !(options.altitude_m > 0.0)) {
    throw render::InputError("bench render: frames and rounds must be >= 1 and the altitude > 0");
  }
  render::CameraParams camera_params;
  if (!options.camera.empty()) camera_params = rig::LoadCameraParams(options.camera);
  const render::CameraModel camera(camera_params);
  nlohmann::json result;
  result["width"] = camera.width();
  result["height"] = camera.height();
  result["altitude_m"] = options.altitude_m;
  result["frames_per_round"] = options.frames;
  result["rounds"] = options.rounds;
  result["method"] =
      "each round times `frames` consecutive frames per case, cases interleaved; the median round is reported. "
      "Frames include the draw, glReadPixels and the conversion to the output cv::Mat (BGR). Renderer: "
      "full-screen pass with per-pixel distorted rays; baseline: one textured quad of the same mipmapped texture, "
      "same output size and read-back.";

  // The orthophoto (reference) case, with its baseline.
  std::shared_ptr<const render::World> ortho;
  try {
    ortho = LoadWorld(options.orthophoto_world);
  } catch (const render::InputError& e) {
    result["orthophoto"] = {{"available", false}, {"error", e.what()}};
  }
  cv::Mat frame;
  if (ortho) {
    render::Renderer renderer(camera, ortho);
    render::BareQuad quad(ortho, camera.width(), camera.height(), camera.params().mono);
    result["backend"] = renderer.backend_name();
    result["software"] = renderer.software();
    // The renderer and the baseline over the same ground at `altitude`, interleaved.
    auto measure = [&](double altitude, int frames, Timing& tr, Timing& tq) {
      const double mpp = altitude / camera.fx();
      auto render_frame = [&](int i) { renderer.Render(FramePose(camera, *ortho, altitude, i, nullptr), frame); };
      auto quad_frame = [&](int i) {
        Eigen::Vector2d c;
        FramePose(camera, *ortho, altitude, i, &c);
        quad.Render(c.x(), c.y(), mpp, frame);
      };
      for (int i = 0; i < options.warmup_frames; ++i) {
        render_frame(i);
        quad_frame(i);
      }
      for (int r = 0; r < options.rounds; ++r) {
        TimeRound(render_frame, frames, r * frames, tr);
        TimeRound(quad_frame, frames, r * frames, tq);
      }
    };
    Timing tr, tq;
    measure(options.altitude_m, options.frames, tr, tq);
    const double ratio = tr.median() / tq.median();
    nlohmann::json sweep = nlohmann::json::array();
    for (const double altitude : options.sweep_altitudes_m) {
      Timing sr, sq;
      measure(altitude, std::max(1, options.frames / 2), sr, sq);
      sweep.push_back(
          {{"altitude_m", altitude},
           {"fps", 1000.0 / sr.median()},
           {"baseline_fps", 1000.0 / sq.median()},
           {"ratio", sr.median() / sq.median()},
           {"cpu_ratio", sr.Json()["cpu_ms_per_frame"].get<double>() / sq.Json()["cpu_ms_per_frame"].get<double>()}});
    }
    result["orthophoto"] = {
        {"available", true},
        {"world", ortho->Describe()},
        {"distortion", true},
        {"renderer", tr.Json()},
        {"baseline_bare_quad", tq.Json()},
        {"ratio", ratio},
        {"cpu_ratio", tr.Json()["cpu_ms_per_frame"].get<double>() / tq.Json()["cpu_ms_per_frame"].get<double>()},
        {"targets", {{"fps_min", 350.0}, {"ratio_max", 1.3}}},
        {"meets_targets", 1000.0 / tr.median() >= 350.0 && ratio <= 1.3},
        {"by_altitude", sweep}};
  }

  if (!options.generated_world.empty()) {
    const auto gen = LoadWorld(options.generated_world);
    render::Renderer renderer(camera, gen);
    if (!result.contains("backend")) {
      result["backend"] = renderer.backend_name();
      result["software"] = renderer.software();
    }
    auto render_frame = [&](int i) { renderer.Render(FramePose(camera, *gen, options.altitude_m, i, nullptr), frame); };
    for (int i = 0; i < options.warmup_frames; ++i) render_frame(i);
    Timing tg;
    for (int r = 0; r < options.rounds; ++r) TimeRound(render_frame, options.frames, r * options.frames, tg);
    result["generated"] = {{"world", gen->Describe()}, {"distortion", true}, {"renderer", tg.Json()}};
  }
  return result;
}

}  // namespace boomerang::tools

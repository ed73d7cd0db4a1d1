// The boomerang command line. Exit codes (tools/exit_codes.h): 0 success, 2 bad input (a
// scenario, file or option that is wrong: the message names the file, line and key), 1
// anything else.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <string>

#include "tools/bench_physics.h"
#include "tools/exit_codes.h"
#if BOOMERANG_WITH_EGL
#include "render/data_path.h"
#include "tools/bench_closed_loop.h"
#include "tools/bench_detectors_command.h"
#include "tools/bench_nav.h"
#include "tools/bench_render.h"
#include "tools/bench_timing_model.h"
#include "tools/bench_trials.h"
#include "tools/calibrate_command.h"
#include "tools/render_command.h"
#include "tools/trials_command.h"
#endif
#include "tools/fly_command.h"
#include "tools/link_budget_command.h"
#include "tools/params_command.h"

namespace {

// The scenario the README's main command flies: the real orthophoto when the data pack
// is found on the search path (BOOMERANG_DATA, ../shared/data, data/), else the
// generated world.
std::string MainScenario() {
  namespace fs = std::filesystem;
  bool have_autzen = false;
#if BOOMERANG_WITH_EGL
  for (const std::string& dir : boomerang::render::DataSearchPath()) {
    have_autzen = have_autzen || fs::exists(fs::path(dir) / "ground/autzen/autzen.jpg");
  }
#endif
  if (have_autzen && fs::exists("data/scenarios/return_home_autzen.yaml"))
    return "data/scenarios/return_home_autzen.yaml";
  if (fs::exists("data/scenarios/return_home_generated.yaml")) return "data/scenarios/return_home_generated.yaml";
  return "data/scenarios/jammer_loiter.yaml";
}

}  // namespace

int main(int argc, char** argv) {
  // The nav's vision runs on one thread (trials run side by side instead, issue 6); its
  // results do not depend on it, the timings do.
  cv::setNumThreads(1);
  // CLI11 answers --help before it notices an unknown subcommand; scripts probing for a
  // benchmark must get a non-zero exit for one that does not exist.
  if (argc >= 3 && std::string(argv[1]) == "bench") {
    const std::string which = argv[2];
    const bool known = which == "physics" || which == "render" || which == "nav" || which == "closed-loop" ||
                       which == "timing-model" || which == "trials" || which[0] == '-';
    if (!known) {
      std::fprintf(stderr, "error: no benchmark '%s' (have: physics, render, nav, closed-loop, timing-model, trials)\n",
                   which.c_str());
      return boomerang::tools::kExitBadInput;
    }
  }
  CLI::App app{"boomerang: a deterministic test rig for a GPS-denied return-home autopilot"};
  app.require_subcommand(1);

  boomerang::tools::FlyOptions fly;
  CLI::App* fly_cmd = app.add_subcommand("fly", "fly one scenario and write summary.json, trajectory.csv/.png");
  fly_cmd->add_option("scenario", fly.scenario, "scenario YAML file")->required();
  fly_cmd->add_option("--out", fly.out_dir, "output folder")->required();
  fly_cmd->add_option("--seed", fly.seed, "trial seed (default: the scenario's)");
  fly_cmd->add_option("--set", fly.overrides, "override a scenario key: dotted.key=value (repeatable)");
  fly_cmd->add_flag("--quiet", fly.quiet, "print nothing on success");
  fly_cmd->add_flag("--video", fly.video, "write the camera stream to DIR/camera.mp4 (AVI where no MP4 encoder)");
  fly_cmd->add_option("--map-in", fly.map_in, "start with this ground map (from --map-out of an earlier flight)");
  fly_cmd->add_option("--map-out", fly.map_out, "save the nav's ground map to this file at the end");
  fly_cmd->add_flag("--realtime", fly.realtime, "pace sim time to the wall clock (the outputs do not change)");
  fly_cmd->add_option("--gamepad", fly.gamepad,
                      "fly a gamepad's sticks: /dev/input/jsN, or a file of its recorded js_event records; "
                      "writes what was flown as DIR/pilot.csv (pilot.md)");

  CLI::App* bench = app.add_subcommand("bench", "benchmarks (print JSON)");
  bench->require_subcommand(1);
  boomerang::tools::BenchPhysicsOptions bench_physics;
  CLI::App* bench_physics_cmd =
      bench->add_subcommand("physics", "real-time factor of physics+sensors+control vs bare Bullet");
  bench_physics_cmd->add_option("--scenario", bench_physics.scenario,
                                "scenario to fly (default data/scenarios/hover.yaml)");
  bench_physics_cmd->add_option("--seconds", bench_physics.sim_seconds, "simulated seconds per measurement");
  bench_physics_cmd->add_option("--repeats", bench_physics.repeats, "measurements; the best is reported");

#if BOOMERANG_WITH_EGL
  boomerang::tools::BenchRenderOptions bench_render;
  CLI::App* bench_render_cmd =
      bench->add_subcommand("render", "renderer frames/s vs a bare textured quad, with read-back");
  bench_render_cmd->add_option("--frames", bench_render.frames, "timed frames per round and case");
  bench_render_cmd->add_option("--rounds", bench_render.rounds, "rounds (the median counts)");
  bench_render_cmd->add_option("--altitude", bench_render.altitude_m, "height over the ground, m");
  bench_render_cmd->add_option("--camera", bench_render.camera, "camera YAML");

  boomerang::tools::BenchNavOptions bench_nav;
  CLI::App* bench_nav_cmd = bench->add_subcommand("nav", "per-frame time of each vision stage of the nav");
  bench_nav_cmd->add_option("--scenario", bench_nav.scenario, "scenario (camera, world, nav params)");
  bench_nav_cmd->add_option("--frames", bench_nav.frames, "frames along the route");
  bench_nav_cmd->add_option("--repeats", bench_nav.repeats, "timed passes over the frames");

  boomerang::tools::BenchClosedLoopOptions bench_loop;
  CLI::App* bench_loop_cmd = bench->add_subcommand(
      "closed-loop", "real-time factor of the return-home mission vs bare Bullet + bare render + ORB");
  bench_loop_cmd->add_option("--scenario", bench_loop.scenario, "return-home scenario over an orthophoto");
  bench_loop_cmd->add_option("--rates", bench_loop.camera_rates_hz, "camera rates, Hz (default 10 20)");
  bench_loop_cmd->add_option("--seed", bench_loop.seed, "trial seed");

  boomerang::tools::BenchTimingModelOptions bench_timing;
  CLI::App* bench_timing_cmd = bench->add_subcommand(
      "timing-model", "what the two-computer timing model (link, compute model) costs against the flight it times");
  bench_timing_cmd->add_option("--scenario", bench_timing.scenario, "a scenario with timing.profile pc or jetson_tx2");
  bench_timing_cmd->add_option("--seed", bench_timing.seed, "trial seed");

  boomerang::tools::BenchTrialsOptions bench_trials;
  CLI::App* bench_trials_cmd =
      bench->add_subcommand("trials", "Monte Carlo trials per hour with 1 and 2 jobs, and the scaling efficiency");
  bench_trials_cmd->add_option("--scenario", bench_trials.scenario, "scenario with a trials: section");
  bench_trials_cmd->add_option("-n", bench_trials.trials, "trials per measurement (default 6)");
  bench_trials_cmd->add_option("--seed", bench_trials.seed, "run seed");

  boomerang::tools::TrialsOptions trials;
  CLI::App* trials_cmd =
      app.add_subcommand("trials", "Monte Carlo return-home trials: results.jsonl, summary.json, report.png");
  trials_cmd->add_option("scenario", trials.scenario, "scenario YAML (its trials: section says what varies)")
      ->required();
  trials_cmd->add_option("-n", trials.n, "number of trials")->required();
  trials_cmd->add_option("--jobs", trials.jobs, "trials at a time, in threads (default 1)");
  trials_cmd->add_option("--seed", trials.seed, "run seed: trial i's seed follows from (seed, i) only (default 1)");
  trials_cmd->add_option("--out", trials.out_dir, "output folder")->required();
  trials_cmd->add_flag("--resume", trials.resume, "keep the finished trials in --out and run only the missing ones");
  trials_cmd->add_option("--shard", trials.shard, "run part I of K (trials i with i % K == I - 1), for job arrays");
  trials_cmd->add_option("--set", trials.overrides, "override a scenario key for every trial: dotted.key=value");
  trials_cmd->add_flag("--quiet", trials.quiet, "no progress on stderr");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge_cmd = app.add_subcommand("trials-merge", "merge the --out folders of trials shards into one run");
  merge_cmd->add_option("dirs", merge_dirs, "the shards' output folders")->required();
  merge_cmd->add_option("--out", merge_out, "merged output folder")->required();

  boomerang::tools::RenderCommandOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "render one camera frame to an image file");
  render_cmd->add_option("--world", render.world, "world YAML, a name in data/worlds/, or an orthophoto")->required();
  render_cmd->add_option("--pose", render.pose, "x,y,z,roll,pitch,yaw (m, rad; world frame)")->required();
  render_cmd->add_option("--camera", render.camera, "camera YAML (default: IMX219 640x480)");
  render_cmd->add_flag("--no-distortion", render.no_distortion, "the ideal pinhole");
  render_cmd->add_option("--out", render.out, "output image (PNG)")->required();

  boomerang::tools::CalibrateOptions calibrate;
  CLI::App* calibrate_cmd =
      app.add_subcommand("calibrate", "chessboard camera calibration (synthetic views or photographs)");
  calibrate_cmd->add_option("--synthetic", calibrate.synthetic, "camera YAML: render the chessboard views with it");
  calibrate_cmd->add_option("--images", calibrate.images, "'GLOB' of photographs of a printed chessboard");
  calibrate_cmd->add_option("--board", calibrate.board, "inner corners, COLSxROWS (default 9x6)");
  calibrate_cmd->add_option("--square", calibrate.square_m, "square size, m");
  calibrate_cmd->add_option("--out", calibrate.out, "camera file to write (OpenCV YAML; ROS camera_info beside it)")
      ->required();
  calibrate_cmd->add_flag("--free-k3", calibrate.free_k3, "estimate k3 too (held at 0 otherwise)");
  calibrate_cmd->add_option("--save-frames", calibrate.save_frames, "write the synthetic views as PNGs here");

  boomerang::tools::BenchDetectorsOptions bench_det;
  CLI::App* bench_det_cmd =
      app.add_subcommand("bench-detectors", "feature-detector benchmark: the paper's Table 4 and more");
  bench_det_cmd->add_option("--world", bench_det.worlds,
                            "world (repeatable; default: autzen when found, and generated)");
  bench_det_cmd->add_option("--detectors", bench_det.detectors, "comma-separated detectors, or all (default)");
  bench_det_cmd->add_option("--out", bench_det.out, "output folder (default out/detectors)");
  bench_det_cmd->add_option("--pair", bench_det.pair, "an external pair: A.png B.png")->expected(2);
  bench_det_cmd->add_option("--homography", bench_det.homography,
                            "H from A to B (OpenCV XML/YAML or Oxford 3-row text)");
  bench_det_cmd->add_option("--families", bench_det.families, "comma-separated families (default all)");
  bench_det_cmd->add_flag("--quick", bench_det.quick, "two levels per family");
  bench_det_cmd->add_option("--repeats", bench_det.repeats, "timed detect() calls per frame (default 1)");
  bench_det_cmd->add_flag("--quiet", bench_det.quiet, "print nothing on success");
#endif

  CLI::App* main_scenario = app.add_subcommand("main-scenario", "print the scenario the README's main command flies");

  boomerang::tools::ParamsOptions params;
  CLI::App* params_cmd = app.add_subcommand(
      "params", "the scenario keys with unit, range and default (docs/parameters.md), or a scenario's values");
  params_cmd->add_option("scenario", params.scenario, "scenario YAML: print the value of every key it resolves to");
  params_cmd->add_option("--set", params.overrides, "override a scenario key: dotted.key=value (repeatable)");

  boomerang::tools::LinkBudgetOptions link_budget;
  CLI::App* link_budget_cmd = app.add_subcommand(
      "link-budget", "each topic on the serial link between the two computers: rate, size, share (timing.md)");
  link_budget_cmd->add_option("scenario", link_budget.scenario,
                              "scenario YAML (default data/scenarios/return_home_autzen_jetson.yaml)");
  link_budget_cmd->add_option("--set", link_budget.overrides, "override a scenario key: dotted.key=value (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : boomerang::tools::kExitBadInput;
  }

  // The one place errors become exit codes (tools/exit_codes.h).
  return boomerang::tools::RunReportingErrors(
      [&]() -> int {
        if (fly_cmd->parsed()) return boomerang::tools::RunFly(fly);
        if (bench_physics_cmd->parsed()) return boomerang::tools::RunBenchPhysics(bench_physics);
#if BOOMERANG_WITH_EGL
        if (bench_render_cmd->parsed()) {
          std::printf("%s\n", boomerang::tools::RunBenchRender(bench_render).dump(2).c_str());
          return 0;
        }
        if (bench_nav_cmd->parsed()) {
          std::printf("%s\n", boomerang::tools::RunBenchNav(bench_nav).dump(2).c_str());
          return 0;
        }
        if (bench_loop_cmd->parsed()) {
          std::printf("%s\n", boomerang::tools::RunBenchClosedLoop(bench_loop).dump(2).c_str());
          return 0;
        }
        if (bench_timing_cmd->parsed()) {
          std::printf("%s\n", boomerang::tools::RunBenchTimingModel(bench_timing).dump(2).c_str());
          return 0;
        }
        if (bench_trials_cmd->parsed()) {
          std::printf("%s\n", boomerang::tools::RunBenchTrials(bench_trials).dump(2).c_str());
          return 0;
        }
        if (trials_cmd->parsed()) return boomerang::tools::RunTrialsCommand(trials, argv[0]);
        if (merge_cmd->parsed()) return boomerang::tools::RunTrialsMerge(merge_dirs, merge_out);
        if (render_cmd->parsed()) return boomerang::tools::RunRenderCommand(render);
        if (calibrate_cmd->parsed()) return boomerang::tools::RunCalibrate(calibrate);
        if (bench_det_cmd->parsed()) return boomerang::tools::RunBenchDetectors(bench_det);
#endif
        if (params_cmd->parsed()) return boomerang::tools::RunParams(params, std::cout);
        if (link_budget_cmd->parsed()) return boomerang::tools::RunLinkBudget(link_budget, std::cout);
        if (main_scenario->parsed()) {
          std::printf("%s\n", MainScenario().c_str());
          return 0;
        }
        return boomerang::tools::kExitFailure;  // CLI11 made sure some command was given
      },
      std::cerr);
}

#include "tools/bench_detectors_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "render/data_path.h"
#include "render/input_error.h"
#include "render/renderer.h"
#include "rig/base/bad_input.h"
#include "rig/base/rng.h"
#include "rig/config/render_config.h"
#include "tools/detector_bench/bench_runner.h"
#include "tools/detector_bench/detector_registry.h"
#include "tools/detector_bench/homography.h"
#include "tools/detector_bench/pair_set.h"
#include "tools/detector_bench/report_files.h"
#include "tools/detector_bench/report_plots.h"
#include "tools/detector_bench/table_rows.h"
#include "tools/exit_codes.h"

namespace boomerang::tools {

namespace db = tools::detector_bench;

namespace {

// OpenCV on one thread for the run (timings and determinism), restored afterwards.
class OneThread {
 public:
  OneThread() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~OneThread() { cv::setNumThreads(previous_); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

 private:
  int previous_;
};

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

struct LoadedWorld {
  std::string name;
  std::shared_ptr<const render::World> world;
};

LoadedWorld LoadWorld(const std::string& arg) {
  const std::string path = render::ResolveWorldArgument(arg);
  const std::string ext = std::filesystem::path(path).extension().string();
  render::WorldParams params;
  if (ext == ".yaml" || ext == ".yml") {
    params = rig::LoadWorldParams(path);
  } else {
    params.type = render::WorldParams::Type::kOrthophoto;
    params.orthophoto.image = path;
  }
  const bool bare = arg.find('/') == std::string::npos && std::filesystem::path(arg).extension().empty();
  return {bare ? arg : std::filesystem::path(path).stem().string(), render::World::Load(params)};
}

// Where the reference view looks: the Autzen stadium and its car parks (the extent's
// centre, by the river, is mostly grass and water); elsewhere the world's centre.
Eigen::Vector2d ViewCentre(const LoadedWorld& w) {
  if (w.name == "autzen") return {40.0, 250.0};
  return 0.5 * (w.world->extent_min() + w.world->extent_max());
}

// Two levels per family: enough to exercise everything, quickly.
void MakeQuick(db::PairSetParams& p) {
  p.rotations_deg = {30, 90};
  p.altitude_factors = {0.71, 1.41};
  p.overlaps_pct = {70, 40};
  p.tilts_deg = {15, 30};
  p.gaussian_sigmas_px = {2};
  p.motion_blur_px = {10};
  p.gain_offsets = {{1.0, 40.0}, {1.5, -64.0}};
  p.noise_sigmas = {5};
}

std::string CommandLine(const BenchDetectorsOptions& o) {
  if (!o.command_line.empty()) return o.command_line;
  std::string s = "boomerang bench-detectors";
  for (const std::string& w : o.worlds) s += " --world " + w;
  if (o.detectors != "all") s += " --detectors " + o.detectors;
  s += " --out " + o.out;
  if (!o.pair.empty()) s += " --pair " + o.pair[0] + " " + o.pair[1] + " --homography " + o.homography;
  if (!o.families.empty()) s += " --families " + o.families;
  if (o.quick) s += " --quick";
  if (o.repeats != 1) s += " --repeats " + std::to_string(o.repeats);
  return s;
}

cv::Mat ReadImage(const std::string& path) {
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty()) throw BadInput(path + ": cannot read the image");
  return m;
}

int BenchDetectors(const BenchDetectorsOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> detectors;
  db::PairSetParams pair_params;
  std::vector<LoadedWorld> worlds;
  std::vector<std::string> notes;
  cv::Mat ext_a, ext_b;
  cv::Matx33d ext_H = cv::Matx33d::eye();
  detectors = db::ParseDetectorList(options.detectors);
  if (options.out.empty()) throw BadInput("--out: no output folder given");
  if (options.repeats < 1 || options.repeats > 20) throw BadInput("--repeats must be in [1, 20]");
  if (!(options.altitude_m > 0.0 && options.altitude_m <= 5000.0)) {
    throw BadInput("--altitude must be in (0, 5000] m");
  }
  pair_params.altitude_m = options.altitude_m;
  pair_params.families = SplitList(options.families);
  if (options.quick) MakeQuick(pair_params);
  if (!options.pair.empty() || !options.homography.empty()) {
    if (options.pair.size() != 2) throw BadInput("--pair: give two images, A.png B.png");
    if (options.homography.empty()) throw BadInput("--pair needs --homography H (the 3x3 map from A to B)");
    ext_a = ReadImage(options.pair[0]);
    ext_b = ReadImage(options.pair[1]);
    ext_H = db::ReadHomography(options.homography);
  }
  std::vector<std::string> world_args = options.worlds;
  if (world_args.empty() && options.pair.empty()) {
    // The real orthophoto when the data pack is there, and always the generated world.
    try {
      worlds.push_back(LoadWorld("autzen"));
    } catch (const render::InputError& e) {
      notes.push_back(std::string("autzen orthophoto not found, skipped: ") + e.what());
    }
    world_args = {"generated"};
  }
  for (const std::string& w : world_args) worlds.push_back(LoadWorld(w));
  for (const std::string& n : notes) err << "note: " << n << "\n";

  const OneThread one_thread;
  // Keep freed memory mapped: glibc otherwise hands large blocks back to the kernel and
  // a detector's next buffers are fresh pages, whose faults (costly on a virtual machine)
  // then count as detection time — after KAZE's large frees, HARRIS took 19 ms, not 3.
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
  db::PairSet set;
  db::ReportInfo info;
  info.frame_size = cv::Size(512, 512);
  const render::CameraModel camera(db::BenchCameraParams());
  Rng noise = Rng::Stream(options.seed, "detector_bench/noise");
  for (const LoadedWorld& w : worlds) {
    db::PairSetParams p = pair_params;
    const Eigen::Vector2d mid = ViewCentre(w);
    p.centre_x_m = mid.x();
    p.centre_y_m = mid.y();
    render::Renderer renderer(camera, w.world);
    const std::size_t before = set.pairs.size();
    db::RenderPairs(renderer, w.name, p, noise, set);
    info.worlds.push_back(w.name + ": " + w.world->Describe() + "; reference view over (" + db::Fixed(p.centre_x_m, 1) +
                          ", " + db::Fixed(p.centre_y_m, 1) + ") m at " + db::Fixed(p.altitude_m, 0) +
                          " m, north-up; " + std::to_string(set.pairs.size() - before) + " pairs");
    if (!options.quiet) out << "rendered " << (set.pairs.size() - before) << " pairs over " << w.name << "\n";
  }
  if (!options.pair.empty()) {
    db::AddExternalPair(ext_a, ext_b, ext_H,
                        std::filesystem::path(options.pair[0]).filename().string() + " -> " +
                            std::filesystem::path(options.pair[1]).filename().string(),
                        set);
    info.worlds.push_back("external: " + options.pair[0] + " -> " + options.pair[1] + " with " + options.homography);
    if (worlds.empty()) info.frame_size = ext_a.size();
  }

  db::BenchParams params;
  params.time_repeats = options.repeats;
  if (!options.quiet) {
    out << "detecting with " << detectors.size() << " detectors on " << set.images.size() << " frames ("
        << set.pairs.size() << " pairs)\n";
  }
  const std::vector<db::DetectorResults> results = db::RunBench(set, detectors, params, options.quiet ? nullptr : &out);
  const std::vector<db::TableRow> rows = db::Aggregate(set, results);

  info.command = CommandLine(options);
  info.params = params;
  info.machine = std::to_string(std::thread::hardware_concurrency()) + " CPU threads; OpenCV " + CV_VERSION +
                 " on 1 thread (cv::setNumThreads(1))";
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec) throw BadInput(options.out + ": cannot create the folder: " + ec.message());
  const fs::path dir(options.out);
  info.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  db::WriteTableCsv((dir / "table.csv").string(), rows);
  db::WritePairsCsv((dir / "pairs.csv").string(), set, results);
  db::WriteTableMarkdown((dir / "table.md").string(), rows, info);
  db::PlotAgainstLevel((dir / "repeatability_vs_rotation.png").string(), set, results, "rotation",
                       db::PlotMetric::kRepeatability, "rotation, deg");
  db::PlotAgainstLevel((dir / "repeatability_vs_scale.png").string(), set, results, "scale",
                       db::PlotMetric::kRepeatability, "altitude factor");
  db::PlotAgainstLevel((dir / "tracked_vs_rotation.png").string(), set, results, "rotation", db::PlotMetric::kTracked,
                       "rotation, deg");
  db::PlotTimeVsKeypoints((dir / "time_vs_keypoints.png").string(), rows);
  nlohmann::json summary = db::SummaryJson(set, results, rows, info);
  summary["notes"] = notes;
  std::ofstream js((dir / "summary.json").string());
  js << summary.dump(2) << "\n";
  if (!js) throw std::runtime_error((dir / "summary.json").string() + ": cannot write");

  if (!options.quiet) {
    out << "\n"
        << std::left << std::setw(8) << "detector" << std::right << std::setw(10) << "keypoints" << std::setw(10)
        << "tracked%" << std::setw(10) << "drift px" << std::setw(10) << "CPU ms" << std::setw(8) << "rep%"
        << std::setw(8) << "MS%" << std::setw(8) << "H@3px"
        << "\n";
    for (const db::TableRow& r : rows) {
      if (r.world != "all" || r.family != "all") continue;
      out << std::left << std::setw(8) << r.detector << std::right;
      if (!r.available) {
        out << "  " << r.note << "\n";
        continue;
      }
      out << std::setw(10) << db::Fixed(r.keypoints, 0) << std::setw(10) << db::Fixed(r.tracked_pct, 2) << std::setw(10)
          << db::Fixed(r.drift_px, 3) << std::setw(10) << db::Fixed(r.cpu_ms, 1) << std::setw(8)
          << db::Fixed(r.repeatability_pct, 1) << std::setw(8) << db::Fixed(r.matching_score_pct, 1) << std::setw(8)
          << db::Fixed(r.h_acc_3px_pct, 0) << "\n";
    }
    out << "\nwrote " << options.out << "/table.csv, table.md, pairs.csv, summary.json and plots ("
        << db::Fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1) << " s)\n";
  }
  return kExitOk;
}

}  // namespace

int RunBenchDetectors(const BenchDetectorsOptions& options, std::ostream& out, std::ostream& err) {
  return RunReportingErrors([&] { return BenchDetectors(options, out, err); }, err);
}

int RunBenchDetectors(const BenchDetectorsOptions& options) { return RunBenchDetectors(options, std::cout, std::cerr); }

}  // namespace boomerang::tools

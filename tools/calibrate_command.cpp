#include "tools/calibrate_command.h"

#include <glob.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "nav/vision/calibration.h"
#include "nav/vision/camera_file.h"
#include "nav/vision/chessboard.h"
#include "rig/base/bad_input.h"
#include "rig/config/render_config.h"
#include "tools/calibration/calibration_target.h"
#include "tools/exit_codes.h"

namespace boomerang::tools {

namespace {

// "9x6" -> (9, 6).
void ParseBoard(const std::string& text, nav::ChessboardParams& board) {
  const std::size_t x = text.find_first_of("xX");
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(s);
  };
  const int cols = x == std::string::npos ? -1 : number(text.substr(0, x));
  const int rows = x == std::string::npos ? -1 : number(text.substr(x + 1));
  if (cols < 2 || rows < 2 || cols > 64 || rows > 64) {
    throw BadInput("--board: '" + text + "' is not COLSxROWS (inner corners, each in [2, 64], e.g. 9x6)");
  }
  if (cols == rows)
    throw BadInput("--board: " + text + ": use a board with cols != rows (its orientation must be unique)");
  board.cols = cols;
  board.rows = rows;
}

// The files a shell pattern names (glob(3): *, ? and [...] classes mean what they mean in
// a shell), sorted bytewise so the order never depends on the locale or the file system.
std::vector<std::string> GlobFiles(const std::string& pattern) {
  glob_t matches{};
  std::vector<std::string> files;
  if (::glob(pattern.c_str(), 0, nullptr, &matches) == 0) {
    for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
      if (std::filesystem::is_regular_file(matches.gl_pathv[i])) files.emplace_back(matches.gl_pathv[i]);
    }
  }
  globfree(&matches);
  std::sort(files.begin(), files.end());
  return files;
}

std::string Fmt(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

struct Views {
  std::vector<nav::CalibrationView> found;
  std::vector<std::string> missed;
  cv::Size image_size;
  int total = 0;
};

void AddView(const cv::Mat& image, const std::string& name, const nav::ChessboardParams& board, Views& views) {
  if (views.total == 0) views.image_size = image.size();
  ++views.total;
  if (image.size() != views.image_size) {
    throw BadInput(name + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                   " px, but the first image is " + std::to_string(views.image_size.width) + "x" +
                   std::to_string(views.image_size.height) + " (all views must come from one camera setting)");
  }
  const auto corners = nav::FindChessboard(image, board);
  if (!corners) {
    views.missed.push_back(name);
    return;
  }
  views.found.push_back({nav::ChessboardObjectPoints(board), *corners, name});
}

void PrintResult(const nav::CalibrationResult& r, std::ostream& out) {
  const nav::CameraIntrinsics& in = r.intrinsics;
  out << "RMS reprojection error: " << Fmt("%.4f", r.rms_px) << " px\n";
  out << "intrinsics: fx " << Fmt("%.4f", in.fx()) << "  fy " << Fmt("%.4f", in.fy()) << "  cx " << Fmt("%.4f", in.cx())
      << "  cy " << Fmt("%.4f", in.cy()) << " px\n";
  out << "distortion: k1 " << Fmt("%.6f", in.k1()) << "  k2 " << Fmt("%.6f", in.k2()) << "  p1 " << Fmt("%.6f", in.p1())
      << "  p2 " << Fmt("%.6f", in.p2()) << "  k3 " << Fmt("%.6f", in.k3()) << (r.k3_fixed ? " (held)" : "") << "\n";
  out << "1-sigma:    fx " << Fmt("%.3f", r.std_dev[0]) << "  fy " << Fmt("%.3f", r.std_dev[1]) << "  cx "
      << Fmt("%.3f", r.std_dev[2]) << "  cy " << Fmt("%.3f", r.std_dev[3]) << " px, k1 " << Fmt("%.6f", r.std_dev[4])
      << "\n";
  double worst = 0.0;
  std::string worst_name;
  for (std::size_t i = 0; i < r.per_view_rms_px.size(); ++i) {
    if (r.per_view_rms_px[i] > worst) {
      worst = r.per_view_rms_px[i];
      worst_name = r.view_names[i];
    }
  }
  out << "worst view: " << worst_name << " (" << Fmt("%.4f", worst) << " px RMS)\n";
}

void PrintTruthError(const nav::CameraIntrinsics& c, const render::CameraModel& truth, std::ostream& out) {
  const double k1 = truth.distortion().k1;
  out << "vs true camera: fx " << Fmt("%+.4f", 100.0 * (c.fx() - truth.fx()) / truth.fx()) << " %  fy "
      << Fmt("%+.4f", 100.0 * (c.fy() - truth.fy()) / truth.fy()) << " %  cx " << Fmt("%+.4f", c.cx() - truth.cx())
      << " px  cy " << Fmt("%+.4f", c.cy() - truth.cy()) << " px  k1 "
      << (k1 != 0.0 ? Fmt("%+.4f", 100.0 * (c.k1() - k1) / std::abs(k1)) + " %" : Fmt("%+.6f", c.k1() - k1)) << "  (k2 "
      << Fmt("%+.5f", c.k2() - truth.distortion().k2) << ", p1 " << Fmt("%+.6f", c.p1() - truth.distortion().p1)
      << ", p2 " << Fmt("%+.6f", c.p2() - truth.distortion().p2) << " absolute)\n";
  out << "true camera:    fx " << Fmt("%.4f", truth.fx()) << "  fy " << Fmt("%.4f", truth.fy()) << "  cx "
      << Fmt("%.4f", truth.cx()) << "  cy " << Fmt("%.4f", truth.cy()) << "  k1 " << Fmt("%.6f", k1) << "  k2 "
      << Fmt("%.6f", truth.distortion().k2) << "  p1 " << Fmt("%.6f", truth.distortion().p1) << "  p2 "
      << Fmt("%.6f", truth.distortion().p2) << "  k3 " << Fmt("%.6f", truth.distortion().k3) << "\n";
}

}  // namespace

std::string RosCameraInfoPath(const std::string& out_yaml) {
  std::filesystem::path p(out_yaml);
  const std::string ext = p.extension().string();
  if (ext == ".yaml" || ext == ".yml") p.replace_extension();
  return p.string() + ".ros.yaml";
}

namespace {

int Calibrate(const CalibrateOptions& options, std::ostream& out) {
  nav::ChessboardParams board;
  nav::CalibrationParams calib;
  calib.fix_k3 = !options.free_k3;
  Views views;
  std::string camera_name = "camera";
  std::unique_ptr<render::CameraModel> truth;
  if (options.out.empty()) throw BadInput("--out: no output file given");
  if (options.synthetic.empty() == options.images.empty()) {
    throw BadInput("give exactly one of --synthetic CAMERA.yaml and --images 'GLOB'");
  }
  ParseBoard(options.board, board);
  if (!(options.square_m > 0.0) || !std::isfinite(options.square_m)) {
    throw BadInput("--square: " + Fmt("%g", options.square_m) + " must be a positive length in metres");
  }
  board.square_m = options.square_m;

  if (!options.synthetic.empty()) {
    const render::CameraParams camera = rig::LoadCameraParams(options.synthetic);
    truth = std::make_unique<render::CameraModel>(camera);
    camera_name = std::filesystem::path(options.synthetic).stem().string();
    CalibrationTargetParams target_params;
    target_params.cols = board.cols;
    target_params.rows = board.rows;
    target_params.square_m = board.square_m;
    const auto target = std::make_unique<CalibrationTarget>(camera, target_params);
    out << "rendering " << target->view_count() << " views of a " << board.cols << "x" << board.rows
        << " chessboard (backend: " << target->backend_name() << ")\n";
    msgs::Image frame;
    for (int i = 0; i < target->view_count(); ++i) {
      target->Render(i, frame);
      const std::string name = "view " + std::to_string(i);
      if (!options.save_frames.empty()) {
        std::filesystem::create_directories(options.save_frames);
        char file[32];
        std::snprintf(file, sizeof file, "view_%02d.png", i);
        cv::imwrite((std::filesystem::path(options.save_frames) / file).string(), frame.pixels);
      }
      AddView(frame.pixels, name, board, views);
    }
  } else {
    const std::vector<std::string> files = GlobFiles(options.images);
    if (files.empty()) throw BadInput("--images: no file matches '" + options.images + "'");
    for (const std::string& f : files) {
      cv::Mat image;
      try {
        image = cv::imread(f, cv::IMREAD_GRAYSCALE);
      } catch (const cv::Exception&) {
        image.release();
      }
      if (image.empty()) throw BadInput(std::string(f) + ": cannot read the image (unreadable or not an image)");
      AddView(image, f, board, views);
    }
  }
  out << "chessboard (" << board.cols << "x" << board.rows << " inner corners) found in " << views.found.size()
      << " of " << views.total << " images, " << views.image_size.width << "x" << views.image_size.height << " px\n";
  for (const std::string& m : views.missed) out << "  not found: " << m << "\n";
  if (views.found.empty()) {
    throw BadInput("no " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                   " chessboard found in any of the " + std::to_string(views.total) +
                   " images (check --board: it counts inner corners, one less than the squares)");
  }
  const nav::CalibrationResult result = nav::Calibrate(views.found, views.image_size, calib);
  PrintResult(result, out);
  if (truth) PrintTruthError(result.intrinsics, *truth, out);
  nav::CameraFile file{result.intrinsics, result.rms_px, result.views_used};
  nav::WriteCameraFile(options.out, file);
  const std::string ros = RosCameraInfoPath(options.out);
  nav::WriteRosCameraInfo(ros, result.intrinsics, camera_name);
  out << "wrote " << options.out << " (OpenCV FileStorage) and " << ros << " (ROS camera_info)\n";
  return kExitOk;
}

}  // namespace

int RunCalibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& err) {
  return RunReportingErrors([&] { return Calibrate(options, out); }, err);
}

int RunCalibrate(const CalibrateOptions& options) { return RunCalibrate(options, std::cout, std::cerr); }

}  // namespace boomerang::tools

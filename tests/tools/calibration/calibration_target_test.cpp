// The synthetic chessboard target and the whole calibration pipeline over it:
// rig::CalibrationTarget (rendered, distortion on) -> nav::FindChessboard ->
// nav::Calibrate -> camera file -> nav::Undistorter, and `boomerang calibrate`.
#include "tools/calibration/calibration_target.h"

#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "nav/vision/calibration.h"
#include "nav/vision/camera_file.h"
#include "nav/vision/camera_intrinsics_cv.h"
#include "nav/vision/chessboard.h"
#include "nav/vision/undistorter.h"
#include "rig/config/render_config.h"
#include "tools/calibrate_command.h"

namespace boomerang::tools {
namespace {

namespace fs = std::filesystem;

const std::string kCameraYaml = std::string(BOOMERANG_SOURCE_DIR) + "/data/cameras/imx219_640x480.yaml";

struct Run {
  std::vector<msgs::Image> frames;
  std::vector<nav::CalibrationView> views;
  nav::CalibrationResult result;
  double worst_corner_px = 0.0;  // detected vs true corners
};

nav::ChessboardParams Board(const CalibrationTargetParams& t) {
  nav::ChessboardParams b;
  b.cols = t.cols;
  b.rows = t.rows;
  b.square_m = t.square_m;
  return b;
}

Run CalibrateOnce() {
  CalibrationTarget target(rig::LoadCameraParams(kCameraYaml));
  Run run;
  run.frames = target.RenderAll();
  const nav::ChessboardParams board = Board(target.params());
  for (int i = 0; i < target.view_count(); ++i) {
    const auto corners = nav::FindChessboard(run.frames[static_cast<std::size_t>(i)].pixels, board);
    if (!corners) continue;
    const auto truth = target.TrueCorners(i);
    // FindChessboard may start at either end of the board (its 180-degree symmetry).
    double fwd = 0.0, rev = 0.0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      fwd = std::max(fwd, static_cast<double>(cv::norm((*corners)[k] - truth[k])));
      rev = std::max(rev, static_cast<double>(cv::norm((*corners)[k] - truth[truth.size() - 1 - k])));
    }
    run.worst_corner_px = std::max(run.worst_corner_px, std::min(fwd, rev));
    run.views.push_back({nav::ChessboardObjectPoints(board), *corners, "view " + std::to_string(i)});
  }
  run.result = nav::Calibrate(run.views, run.frames.front().pixels.size());
  return run;
}

const Run& Shared() {
  static const Run run = CalibrateOnce();
  return run;
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("boomerang_calibration_test_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string File(const std::string& name) const { return (path / name).string(); }
};

// RMS reprojection error of the best pinhole pose (no distortion) through the corners.
double PinholeFitRms(const std::vector<cv::Point2f>& corners, const nav::ChessboardParams& board,
                     const cv::Matx33d& k) {
  const auto object = nav::ChessboardObjectPoints(board);
  cv::Vec3d rvec, tvec;
  cv::solvePnP(object, corners, k, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_ITERATIVE);
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, k, cv::noArray(), projected);
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) sum += std::pow(cv::norm(projected[i] - corners[i]), 2);
  return std::sqrt(sum / static_cast<double>(corners.size()));
}

}  // namespace

TEST_CASE("Target: the planned views fit the frame, the camera above the board", "[rig][calibration]") {
  const render::CameraParams params = rig::LoadCameraParams(kCameraYaml);
  CalibrationTarget target(params);
  CHECK(target.view_count() == static_cast<int>(DefaultCalibrationPlan().size()));
  const render::CameraModel& cam = target.camera();
  int near_corner = 0;
  for (int i = 0; i < target.view_count(); ++i) {
    CHECK(target.X_WC(i).translation().z() > 0.0);
    for (const cv::Point2f& p : target.TrueCorners(i)) {
      CHECK(p.x > 0.0f);
      CHECK(p.x < cam.width() - 1.0f);
      CHECK(p.y > 0.0f);
      CHECK(p.y < cam.height() - 1.0f);
      // Within 80 px of an image corner: where distortion is largest.
      const double dx = std::min(p.x, cam.width() - 1.0f - p.x), dy = std::min(p.y, cam.height() - 1.0f - p.y);
      if (dx < 80.0 && dy < 80.0) ++near_corner;
    }
  }
  CHECK(near_corner >= 12);
  const cv::Mat texture = MakeChessboardTexture(target.params());
  CHECK(texture.cols == (9 + 1 + 2) * 128);
  CHECK(texture.rows == (6 + 1 + 2) * 128);
  CalibrationTargetParams bad;
  bad.cols = bad.rows = 6;
  CHECK_THROWS_AS(CalibrationTarget(params, bad), boomerang::ParamError);
}

TEST_CASE("Calibration on the synthetic views recovers the true camera", "[rig][calibration]") {
  const Run& run = Shared();
  const render::CameraModel truth(rig::LoadCameraParams(kCameraYaml));
  REQUIRE(run.frames.size() == DefaultCalibrationPlan().size());
  CHECK(run.views.size() == run.frames.size());  // the board is found in every view
  const nav::CameraIntrinsics& c = run.result.intrinsics;
  const double fx_pct = 100.0 * std::abs(c.fx() / truth.fx() - 1.0);
  const double fy_pct = 100.0 * std::abs(c.fy() / truth.fy() - 1.0);
  const double k1_pct = 100.0 * std::abs(c.k1() / truth.distortion().k1 - 1.0);
  CHECK(fx_pct < 0.3);
  CHECK(fy_pct < 0.3);
  CHECK(std::abs(c.cx() - truth.cx()) < 1.0);
  CHECK(std::abs(c.cy() - truth.cy()) < 1.0);
  CHECK(k1_pct < 3.0);
  CHECK(run.result.rms_px < 0.2);
  CHECK(run.worst_corner_px < 0.5);
  WARN("synthetic calibration: RMS " << run.result.rms_px << " px; fx " << fx_pct << " %, fy " << fy_pct << " %, cx "
                                     << c.cx() - truth.cx() << " px, cy " << c.cy() - truth.cy() << " px, k1 " << k1_pct
                                     << " %; worst corner " << run.worst_corner_px << " px");
}

TEST_CASE("Determinism: the same frames and intrinsics twice", "[rig][calibration]") {
  const Run& first = Shared();
  const Run second = CalibrateOnce();
  REQUIRE(second.frames.size() == first.frames.size());
  for (std::size_t i = 0; i < first.frames.size(); ++i) {
    CHECK(first.frames[i].t_sample == second.frames[i].t_sample);
    CHECK(cv::norm(first.frames[i].pixels, second.frames[i].pixels, cv::NORM_INF) == 0.0);
  }
  CHECK(second.result.rms_px == first.result.rms_px);
  for (int i = 0; i < 9; ++i) {
    CHECK(CvCameraMatrix(second.result.intrinsics).val[i] == CvCameraMatrix(first.result.intrinsics).val[i]);
  }
  for (int i = 0; i < 5; ++i) CHECK(second.result.intrinsics.distortion[i] == first.result.intrinsics.distortion[i]);
}

TEST_CASE("The undistorter straightens a rendered, distorted board", "[rig][calibration]") {
  const Run& run = Shared();
  const nav::ChessboardParams board = Board(CalibrationTargetParams{});
  const nav::Undistorter undistorter(run.result.intrinsics);
  msgs::Image out;
  double worst_after = 0.0, worst_before = 0.0;
  // The centred views that fill most of the frame (the largest distortion).
  for (int view : {0, 1, 2, 3}) {
    const msgs::Image& frame = run.frames[static_cast<std::size_t>(view)];
    const auto raw = nav::FindChessboard(frame.pixels, board);
    REQUIRE(raw);
    worst_before = std::max(worst_before, PinholeFitRms(*raw, board, undistorter.new_camera_matrix()));
    undistorter.Undistort(frame, out);
    const auto straight = nav::FindChessboard(out.pixels, board);
    REQUIRE(straight);
    worst_after = std::max(worst_after, PinholeFitRms(*straight, board, undistorter.new_camera_matrix()));
  }
  CHECK(worst_after < 0.3);
  CHECK(worst_before > 2.0);
  WARN("pinhole fit RMS (worst of 4 views): raw " << worst_before << " px, undistorted " << worst_after << " px");
}

TEST_CASE("calibrate --synthetic writes both camera files", "[rig][calibration][tools]") {
  TempDir dir;
  tools::CalibrateOptions o;
  o.synthetic = kCameraYaml;
  o.out = dir.File("imx219.yaml");
  std::ostringstream out, err;
  REQUIRE(tools::RunCalibrate(o, out, err) == 0);
  CHECK_THAT(out.str(), Catch::Contains("RMS reprojection error") && Catch::Contains("vs true camera") &&
                            Catch::Contains("fx") && Catch::Contains("k1"));
  const nav::CameraFile file = nav::ReadCameraFile(o.out);
  const Run& run = Shared();
  CHECK(file.intrinsics.fx() == run.result.intrinsics.fx());
  CHECK(file.intrinsics.k1() == run.result.intrinsics.k1());
  CHECK(file.views == static_cast<int>(run.views.size()));
  CHECK(fs::exists(dir.File("imx219.ros.yaml")));
  CHECK(tools::RosCameraInfoPath(o.out) == dir.File("imx219.ros.yaml"));
}

TEST_CASE("calibrate --images: photographs of the board", "[rig][calibration][tools]") {
  TempDir dir;
  const Run& run = Shared();
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    cv::imwrite(dir.File("img_" + std::to_string(100 + i) + ".png"), run.frames[i].pixels);
  }
  tools::CalibrateOptions o;
  o.images = dir.File("*.png");
  o.board = "9x6";
  o.square_m = 0.025;
  o.out = dir.File("photo.yaml");
  std::ostringstream out, err;
  REQUIRE(tools::RunCalibrate(o, out, err) == 0);
  CHECK_THAT(out.str(), Catch::Contains("found in 23 of 23 images") && Catch::Contains("RMS reprojection error"));
  // The same corners from PNG files (read grey) as from the frames: the same camera.
  const nav::CameraFile file = nav::ReadCameraFile(o.out);
  CHECK(file.intrinsics.fx() == Approx(run.result.intrinsics.fx()).epsilon(1e-6));
  CHECK(file.intrinsics.k1() == Approx(run.result.intrinsics.k1()).epsilon(1e-4));
}

TEST_CASE("calibrate: bad input exits 2 with a clear message", "[rig][calibration][tools]") {
  TempDir dir;
  const Run& run = Shared();
  cv::imwrite(dir.File("a_good.png"), run.frames.front().pixels);
  tools::CalibrateOptions o;
  o.images = dir.File("*.png");
  o.out = dir.File("photo.yaml");
  auto fails = [&](const tools::CalibrateOptions& bad, const std::string& needle) {
    std::ostringstream o2, e2;
    const int rc = tools::RunCalibrate(bad, o2, e2);
    CHECK(rc == 2);
    CHECK_THAT(e2.str(), Catch::Contains(needle));
  };
  SECTION("no chessboard in any image") {
    fs::create_directories(dir.path / "empty");
    for (int i = 0; i < 3; ++i) {
      cv::Mat img(480, 640, CV_8UC3, cv::Scalar::all(120));
      cv::circle(img, cv::Point(200 + 80 * i, 240), 60, cv::Scalar::all(20), -1);
      cv::rectangle(img, cv::Rect(50, 50, 100, 60), cv::Scalar::all(230), -1);
      cv::imwrite(dir.File("empty/e" + std::to_string(i) + ".png"), img);
    }
    tools::CalibrateOptions bad = o;
    bad.images = dir.File("empty/*.png");
    fails(bad, "no 9x6 chessboard found in any of the 3 images");
  }
  SECTION("no image matches the glob") {
    tools::CalibrateOptions bad = o;
    bad.images = dir.File("nothing/*.jpg");
    fails(bad, "no file matches");
  }
  SECTION("an unreadable image") {
    std::ofstream(dir.File("zzz_broken.png")) << "not a png";
    fails(o, "zzz_broken.png: cannot read the image");
  }
  SECTION("too few views with the board") { fails(o, "at least 3 views"); }
  SECTION("bad --board, --square, missing --out, both sources") {
    tools::CalibrateOptions bad = o;
    bad.board = "9by6";
    fails(bad, "--board");
    bad.board = "6x6";
    fails(bad, "--board");
    bad = o;
    bad.square_m = 0.0;
    fails(bad, "--square");
    bad = o;
    bad.out.clear();
    fails(bad, "--out");
    bad = o;
    bad.synthetic = kCameraYaml;
    fails(bad, "exactly one of");
  }
  SECTION("a camera YAML that does not parse") {
    std::ofstream(dir.File("bad_camera.yaml")) << "width: [1, 2\n";
    tools::CalibrateOptions bad;
    bad.synthetic = dir.File("bad_camera.yaml");
    bad.out = dir.File("x.yaml");
    fails(bad, "bad_camera.yaml");
  }
}

}  // namespace boomerang::tools

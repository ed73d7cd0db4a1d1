#include "nav/vision/calibration.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "nav/vision/camera_intrinsics_cv.h"
#include "tests/nav/vision/board_images.h"

namespace boomerang::nav {
namespace {

using testing::Board;

// Views spread over the frame and tilted every way; image points from cv::projectPoints,
// with a deterministic +-noise_px pattern.
std::vector<CalibrationView> ProjectedViews(const CameraIntrinsics& cam, double noise_px) {
  const Board board;
  std::vector<CalibrationView> views;
  int n = 0;
  for (int k = 0; k < 12; ++k) {
    const double a = 0.6 * k;
    const auto pose = testing::LookAtBoard(board, 0.35 + 0.02 * (k % 4), 0.45 * std::cos(a), 0.45 * std::sin(a),
                                           0.3 * std::sin(1.7 * k), 0.05 * std::cos(2.3 * k), 0.04 * std::sin(1.1 * k));
    CalibrationView v{testing::BoardPoints(board), testing::ProjectCorners(cam, board, pose, true),
                      "view " + std::to_string(k)};
    for (cv::Point2f& p : v.image_points) {
      // A fixed pseudo-random pattern (Weyl sequence), no library randomness.
      const double u = std::fmod(0.6180339887 * (++n), 1.0), w = std::fmod(0.7548776662 * n, 1.0);
      p.x += static_cast<float>(noise_px * (2.0 * u - 1.0));
      p.y += static_cast<float>(noise_px * (2.0 * w - 1.0));
    }
    views.push_back(std::move(v));
  }
  return views;
}

}  // namespace

TEST_CASE("Exact points: calibration recovers the camera", "[nav][vision][calibration]") {
  const CameraIntrinsics cam = testing::TestCamera();
  const auto views = ProjectedViews(cam, 0.0);
  const CalibrationResult r = Calibrate(views, CvImageSize(cam));
  CHECK(r.rms_px < 1e-3);
  CHECK(r.views_used == 12);
  REQUIRE(r.per_view_rms_px.size() == 12);
  CHECK(r.view_names[3] == "view 3");
  CHECK(r.intrinsics.fx() == Approx(cam.fx()).epsilon(1e-5));
  CHECK(r.intrinsics.fy() == Approx(cam.fy()).epsilon(1e-5));
  CHECK(r.intrinsics.cx() == Approx(cam.cx()).margin(1e-3));
  CHECK(r.intrinsics.cy() == Approx(cam.cy()).margin(1e-3));
  CHECK(r.intrinsics.k1() == Approx(cam.k1()).epsilon(1e-4));
  CHECK(r.intrinsics.k2() == Approx(cam.k2()).epsilon(1e-3));
  CHECK(r.intrinsics.p1() == Approx(cam.p1()).margin(1e-6));
  CHECK(r.intrinsics.k3() == 0.0);  // held
  CHECK(CvImageSize(r.intrinsics) == CvImageSize(cam));
}

TEST_CASE("Noisy points: within the issue's tolerances, and deterministic", "[nav][vision][calibration]") {
  const CameraIntrinsics cam = testing::TestCamera();
  const auto views = ProjectedViews(cam, 0.2);
  const CalibrationResult r = Calibrate(views, CvImageSize(cam));
  CHECK(r.rms_px < 0.2);
  CHECK(std::abs(r.intrinsics.fx() / cam.fx() - 1.0) < 0.003);
  CHECK(std::abs(r.intrinsics.fy() / cam.fy() - 1.0) < 0.003);
  CHECK(std::abs(r.intrinsics.cx() - cam.cx()) < 1.0);
  CHECK(std::abs(r.intrinsics.cy() - cam.cy()) < 1.0);
  CHECK(std::abs(r.intrinsics.k1() / cam.k1() - 1.0) < 0.03);
  CHECK(r.std_dev[0] > 0.0);

  const CalibrationResult again = Calibrate(views, CvImageSize(cam));
  CHECK(again.rms_px == r.rms_px);
  for (int i = 0; i < 9; ++i) CHECK(CvCameraMatrix(again.intrinsics).val[i] == CvCameraMatrix(r.intrinsics).val[i]);
  for (int i = 0; i < 5; ++i) CHECK(again.intrinsics.distortion[i] == r.intrinsics.distortion[i]);
}

TEST_CASE("Free k3 is estimated, fixed tangential holds p1 = p2 = 0", "[nav][vision][calibration]") {
  const CameraIntrinsics cam = testing::TestCamera();
  const auto views = ProjectedViews(cam, 0.0);
  CalibrationParams p;
  p.fix_k3 = false;
  const CalibrationResult free_k3 = Calibrate(views, CvImageSize(cam), p);
  CHECK_FALSE(free_k3.k3_fixed);
  CHECK(std::abs(free_k3.intrinsics.k3()) < 1e-2);  // truth 0, now estimated
  p = {};
  p.fix_tangential = true;
  const CalibrationResult no_tangential = Calibrate(views, CvImageSize(cam), p);
  CHECK(no_tangential.intrinsics.p1() == 0.0);
  CHECK(no_tangential.intrinsics.p2() == 0.0);
  CHECK(no_tangential.rms_px > 1e-3);  // the truth has tangential terms
}

TEST_CASE("Calibration rejects what it cannot use", "[nav][vision][calibration]") {
  const CameraIntrinsics cam = testing::TestCamera();
  auto views = ProjectedViews(cam, 0.0);
  std::vector<CalibrationView> two(views.begin(), views.begin() + 2);
  CHECK_THROWS_AS(Calibrate(two, CvImageSize(cam)), CalibrationError);
  CHECK_THROWS_AS(Calibrate(views, cv::Size(0, 240)), CalibrationError);
  views[1].image_points.pop_back();
  CHECK_THROWS_AS(Calibrate(views, CvImageSize(cam)), CalibrationError);
  CalibrationParams bad;
  bad.max_iterations = 0;
  CHECK_THROWS_AS(Calibrate(ProjectedViews(cam, 0.0), CvImageSize(cam), bad), boomerang::ParamError);
}

}  // namespace boomerang::nav

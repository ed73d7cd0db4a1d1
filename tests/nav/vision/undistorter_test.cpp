#include "nav/vision/undistorter.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "nav/vision/camera_intrinsics_cv.h"
#include "nav/vision/chessboard.h"
#include "tests/nav/vision/board_images.h"

namespace boomerang::nav {
namespace {

// RMS distance of the found corners from the best homography of the board plane (a
// pinhole sees a plane through a homography: lines stay straight).
double PinholeFitRms(const std::vector<cv::Point2f>& corners, const testing::Board& board) {
  std::vector<cv::Point2f> plane;
  for (const cv::Point3f& p : testing::BoardPoints(board)) plane.emplace_back(p.x, p.y);
  const cv::Mat h = cv::findHomography(plane, corners, 0);
  std::vector<cv::Point2f> fitted;
  cv::perspectiveTransform(plane, fitted, h);
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) sum += std::pow(cv::norm(fitted[i] - corners[i]), 2);
  return std::sqrt(sum / static_cast<double>(corners.size()));
}

}  // namespace

TEST_CASE("Undistortion straightens a distorted board", "[nav][vision][undistorter]") {
  const CameraIntrinsics cam = testing::TestCamera();
  const testing::Board board;
  // Close, so the board fills the frame and reaches its distorted edges.
  const auto pose = testing::LookAtBoard(board, 0.21, 0.15, -0.1, 0.05);
  static const cv::Mat drawn = testing::DrawBoard(cam, board, pose, true);
  msgs::Image frame{123456789, drawn};
  ChessboardParams p;
  const auto distorted = FindChessboard(frame.pixels, p);
  REQUIRE(distorted);
  const double before = PinholeFitRms(*distorted, board);

  const Undistorter undistorter(cam);
  msgs::Image out;
  undistorter.Undistort(frame, out);
  CHECK(out.t_sample == frame.t_sample);
  CHECK(out.pixels.size() == frame.pixels.size());
  CHECK(out.pixels.type() == frame.pixels.type());
  const auto straight = FindChessboard(out.pixels, p);
  REQUIRE(straight);
  const double after = PinholeFitRms(*straight, board);
  CHECK(after < 0.3);
  CHECK(before > 1.0);  // the test means something: the raw frame does not fit a pinhole
  WARN("pinhole fit RMS: distorted " << before << " px, undistorted " << after << " px");

  SECTION("the undistorted frame matches the ideal pinhole drawing") {
    const auto ideal = testing::ProjectCorners(cam, board, pose, false);
    double worst = 0.0;
    std::vector<cv::Point2f> rev(ideal.rbegin(), ideal.rend());
    double worst_rev = 0.0;
    for (std::size_t i = 0; i < ideal.size(); ++i) {
      worst = std::max(worst, static_cast<double>(cv::norm((*straight)[i] - ideal[i])));
      worst_rev = std::max(worst_rev, static_cast<double>(cv::norm((*straight)[i] - rev[i])));
    }
    CHECK(std::min(worst, worst_rev) < 0.3);
  }
  SECTION("later frames reuse the output buffer") {
    const uchar* data = out.pixels.data;
    frame.t_sample += 50'000'000;
    undistorter.Undistort(frame, out);
    CHECK(out.pixels.data == data);
    CHECK(out.t_sample == frame.t_sample);
  }
}

TEST_CASE("Undistorter: alpha and bad input", "[nav][vision][undistorter]") {
  const CameraIntrinsics cam = testing::TestCamera();
  CHECK(Undistorter(cam).new_camera_matrix() == CvCameraMatrix(cam));
  UndistorterParams p;
  p.alpha = 1.0;
  // Barrel: keeping every source pixel needs a shorter focal length.
  CHECK(Undistorter(cam, p).new_camera_matrix()(0, 0) < cam.fx());
  p.alpha = 2.0;
  CHECK_THROWS_AS(Undistorter(cam, p), boomerang::ParamError);
  const Undistorter u(cam);
  msgs::Image wrong{0, cv::Mat(100, 100, CV_8UC3, cv::Scalar::all(0))};
  CHECK_THROWS_AS(u.Undistort(wrong), std::invalid_argument);
  CameraIntrinsics zero = cam;
  SetImageSize(zero, cv::Size(0, 0));
  CHECK_THROWS_AS(Undistorter(zero), std::invalid_argument);
}

TEST_CASE("The undistorted camera matrix alone is the one the Undistorter maps to", "[nav][vision][undistorter]") {
  // A keypoint-only front end builds no maps, only this matrix: it must be the same.
  const CameraIntrinsics cam = testing::TestCamera();
  for (double alpha : {-1.0, 0.0, 0.5, 1.0}) {
    INFO("alpha " << alpha);
    UndistorterParams p;
    p.alpha = alpha;
    CHECK(UndistortedCameraMatrix(cam, p) == Undistorter(cam, p).new_camera_matrix());
  }
  UndistorterParams bad;
  bad.border_grey = 300;
  CHECK_THROWS_AS(UndistortedCameraMatrix(cam, bad), boomerang::ParamError);
}

}  // namespace boomerang::nav

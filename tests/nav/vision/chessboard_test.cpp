#include "nav/vision/chessboard.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "nav/vision/camera_intrinsics_cv.h"
#include "tests/nav/vision/board_images.h"

namespace boomerang::nav {
namespace {

using testing::Board;

double WorstError(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, static_cast<double>(cv::norm(a[i] - b[i])));
  return worst;
}

ChessboardParams ParamsFor(const Board& b) {
  ChessboardParams p;
  p.cols = b.cols;
  p.rows = b.rows;
  p.square_m = b.square_m;
  return p;
}

}  // namespace

TEST_CASE("Object points: cols x rows, row-major, square apart", "[nav][vision][chessboard]") {
  ChessboardParams p;
  p.cols = 4;
  p.rows = 3;
  p.square_m = 0.03;
  const auto pts = ChessboardObjectPoints(p);
  REQUIRE(pts.size() == 12);
  CHECK(pts[1].x == Approx(0.03f));
  CHECK(pts[1].y == 0.0f);
  CHECK(pts[4].x == 0.0f);
  CHECK(pts[4].y == Approx(0.03f));
  CHECK(pts[11].z == 0.0f);
}

TEST_CASE("Bad chessboard params throw", "[nav][vision][chessboard]") {
  ChessboardParams p;
  p.cols = 1;
  CHECK_THROWS_AS(boomerang::ValidateParams("chessboard", p), boomerang::ParamError);
  p = {};
  p.square_m = 0.0;
  CHECK_THROWS_AS(ChessboardObjectPoints(p), boomerang::ParamError);
  CHECK_THROWS_AS(FindChessboard(cv::Mat(), ChessboardParams{}), std::invalid_argument);
}

TEST_CASE("Corners found to sub-pixel accuracy in a drawn view", "[nav][vision][chessboard]") {
  const CameraIntrinsics cam = testing::TestCamera();
  const Board board;
  const auto pose = testing::LookAtBoard(board, 0.45, 0.3, -0.2, 0.15);
  static const cv::Mat image = testing::DrawBoard(cam, board, pose, true);
  const auto truth = testing::ProjectCorners(cam, board, pose, true);

  const auto found = FindChessboard(image, ParamsFor(board));
  REQUIRE(found);
  REQUIRE(found->size() == truth.size());
  // The board's 180-degree symmetry: the detector may start at either end.
  std::vector<cv::Point2f> reversed(truth.rbegin(), truth.rend());
  const double err = std::min(WorstError(*found, truth), WorstError(*found, reversed));
  CHECK(err < 0.15);

  SECTION("a colour image gives the same corners") {
    cv::Mat bgr;
    cv::merge(std::vector<cv::Mat>{image, image, image}, bgr);
    const auto c = FindChessboard(bgr, ParamsFor(board));
    REQUIRE(c);
    CHECK(WorstError(*c, *found) < 1e-4);
  }
  SECTION("the sector-based detector agrees") {
    ChessboardParams p = ParamsFor(board);
    p.sector_based = true;
    const auto c = FindChessboard(image, p);
    REQUIRE(c);
    CHECK(std::min(WorstError(*c, truth), WorstError(*c, reversed)) < 0.15);
  }
  SECTION("a big image searched at reduced size is refined at full size") {
    ChessboardParams p = ParamsFor(board);
    p.max_detect_side_px = 320;
    CameraIntrinsics big = cam;
    SetImageSize(big, cv::Size(480, 360));
    SetCameraMatrix(big, cv::Matx33d(405.0, 0.0, 239.5, 0.0, 405.0, 179.5, 0.0, 0.0, 1.0));
    const cv::Mat big_image = testing::DrawBoard(big, board, pose, true, 2);
    const auto big_truth = testing::ProjectCorners(big, board, pose, true);
    const auto c = FindChessboard(big_image, p);
    REQUIRE(c);
    std::vector<cv::Point2f> big_reversed(big_truth.rbegin(), big_truth.rend());
    CHECK(std::min(WorstError(*c, big_truth), WorstError(*c, big_reversed)) < 0.25);
  }
}

TEST_CASE("No chessboard: nullopt", "[nav][vision][chessboard]") {
  cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(128));
  cv::circle(blank, cv::Point(160, 120), 40, cv::Scalar(20), -1);
  CHECK_FALSE(FindChessboard(blank, ChessboardParams{}));
  // A board with other dimensions than asked for is not a match.
  const CameraIntrinsics cam = testing::TestCamera();
  Board board;
  board.cols = 7;
  board.rows = 5;
  const cv::Mat image = testing::DrawBoard(cam, board, testing::LookAtBoard(board, 0.4, 0.1, 0.1, 0.0), true);
  CHECK_FALSE(FindChessboard(image, ChessboardParams{}));
  CHECK(FindChessboard(image, ParamsFor(board)));
}

}  // namespace boomerang::nav

#pragma once
// Finds a chessboard's inner corners in an image, to sub-pixel accuracy: the paper's
// calibration target. OpenCV's detector (cv::findChessboardCorners, or the sector-based
// cv::findChessboardCornersSB) then cv::cornerSubPix.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::nav {

struct ChessboardParams {
  // Inner corners (where four squares meet) per row and per column. A board
  // of 10 x 7 squares has 9 x 6 inner corners. cols != rows makes its orientation unique.
  int cols = 9;
  int rows = 6;
  // Side of one square, m. Only scales the board poses; the intrinsics do not depend on it.
  double square_m = 0.025;
  // Half-size of cornerSubPix's search window, px. Shrunk per image to 0.4 of
  // the smallest spacing between neighbouring corners, so the window never holds two.
  int subpix_window_px = 5;
  // Images with a side longer than this are searched at reduced size (the detector is
  // slow on big photographs), then refined at full size.
  int max_detect_side_px = 1280;
  // Use cv::findChessboardCornersSB (sector-based; more robust to blur and noise)
  // instead of cv::findChessboardCorners.
  bool sector_based = false;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("cols", cols, "", Range::Between(2, 64));
    a->Visit("rows", rows, "", Range::Between(2, 64));
    a->Visit("square_m", square_m, "m", Range::Positive());
    a->Visit("subpix_window_px", subpix_window_px, "px", Range::Between(1, 30));
    a->Visit("max_detect_side_px", max_detect_side_px, "px", Range::AtLeast(320));
    a->Visit("sector_based", sector_based);
  }
};

// The inner corners in the board frame, m: (i * square, j * square, 0), i along a row
// (fastest), j down the columns: the order FindChessboard returns the image points in.
std::vector<cv::Point3f> ChessboardObjectPoints(const ChessboardParams& params);

// The inner corners in `image` (CV_8UC1, CV_8UC3 BGR or CV_8UC4), cols * rows points in
// ChessboardObjectPoints' order; nullopt when the whole board is not found.
std::optional<std::vector<cv::Point2f>> FindChessboard(const cv::Mat& image, const ChessboardParams& params);

}  // namespace boomerang::nav

#include "nav/vision/chessboard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace boomerang::nav {

namespace {

cv::Mat ToGrey(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    throw std::invalid_argument("FindChessboard: the image must be 8-bit with 1, 3 or 4 channels");
  }
  return grey;
}

// Smallest distance between neighbouring corners along rows and columns, px.
double MinSpacing(const std::vector<cv::Point2f>& c, int cols, int rows) {
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const cv::Point2f p = c[static_cast<std::size_t>(j * cols + i)];
      if (i + 1 < cols) best = std::min(best, cv::norm(c[static_cast<std::size_t>(j * cols + i + 1)] - p));
      if (j + 1 < rows) best = std::min(best, cv::norm(c[static_cast<std::size_t>((j + 1) * cols + i)] - p));
    }
  }
  return best;
}

}  // namespace

std::vector<cv::Point3f> ChessboardObjectPoints(const ChessboardParams& params) {
  ValidateParams("chessboard", params);
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(params.cols * params.rows));
  for (int j = 0; j < params.rows; ++j) {
    for (int i = 0; i < params.cols; ++i) {
      points.emplace_back(static_cast<float>(i * params.square_m), static_cast<float>(j * params.square_m), 0.0f);
    }
  }
  return points;
}

std::optional<std::vector<cv::Point2f>> FindChessboard(const cv::Mat& image, const ChessboardParams& params) {
  ValidateParams("chessboard", params);
  if (image.empty()) throw std::invalid_argument("FindChessboard: empty image");
  const cv::Mat grey = ToGrey(image);
  const cv::Size pattern(params.cols, params.rows);

  // Search a reduced copy of a big photograph; refine at full size below.
  const int side = std::max(grey.cols, grey.rows);
  const double scale = side > params.max_detect_side_px ? static_cast<double>(params.max_detect_side_px) / side : 1.0;
  cv::Mat search = grey;
  if (scale < 1.0) cv::resize(grey, search, cv::Size(), scale, scale, cv::INTER_AREA);

  std::vector<cv::Point2f> corners;
  bool found = false;
  if (params.sector_based) {
    found = cv::findChessboardCornersSB(search, pattern, corners,
                                        cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY);
  } else {
    found = cv::findChessboardCorners(
        search, pattern, corners,
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
  }
  if (!found || corners.size() != static_cast<std::size_t>(params.cols * params.rows)) return std::nullopt;
  if (scale < 1.0) {
    // Pixel centres at integers: full = (reduced + 0.5) / scale - 0.5.
    for (cv::Point2f& c : corners) {
      c.x = static_cast<float>((c.x + 0.5) / scale - 0.5);
      c.y = static_cast<float>((c.y + 0.5) / scale - 0.5);
    }
  }
  const double spacing = MinSpacing(corners, params.cols, params.rows);
  const int window = std::clamp(static_cast<int>(std::floor(0.4 * spacing)), 1, params.subpix_window_px);
  cv::cornerSubPix(grey, corners, cv::Size(window, window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  return corners;
}

}  // namespace boomerang::nav

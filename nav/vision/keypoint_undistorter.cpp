#include "nav/vision/keypoint_undistorter.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace boomerang::nav {

namespace {
const cv::TermCriteria kPrecise(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-4);
}  // namespace

KeypointUndistorter::KeypointUndistorter(const CameraIntrinsics& intrinsics, const cv::Matx33d& new_camera_matrix,
                                         int margin_px)
    : intrinsics_(intrinsics), new_camera_matrix_(new_camera_matrix) {
  const cv::Size size = CvImageSize(intrinsics);
  if (size.width <= 0 || size.height <= 0) throw std::invalid_argument("KeypointUndistorter: image size of 0");
  if (margin_px < 0) throw std::invalid_argument("KeypointUndistorter: margin_px must be >= 0");
  // Every raw pixel centre, undistorted once; a mask needs no sub-pixel precision, so
  // OpenCV's default iterations do.
  std::vector<cv::Point2f> raw, undistorted;
  raw.reserve(static_cast<std::size_t>(size.area()));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) raw.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  cv::undistortPoints(raw, undistorted, cv::Mat(CvCameraMatrix(intrinsics)), cv::Mat(CvDistortion(intrinsics)),
                      cv::noArray(), cv::Mat(new_camera_matrix));
  // The same test as OpenCV's KeyPointsFilter::runByImageBorder on an undistorted frame.
  const cv::Rect2f inside(static_cast<float>(margin_px), static_cast<float>(margin_px),
                          static_cast<float>(size.width - 2 * margin_px),
                          static_cast<float>(size.height - 2 * margin_px));
  mask_ = cv::Mat::zeros(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    std::uint8_t* row = mask_.ptr<std::uint8_t>(y);
    for (int x = 0; x < size.width; ++x) {
      if (inside.contains(undistorted[static_cast<std::size_t>(y) * size.width + x])) row[x] = 255;
    }
  }
}

void KeypointUndistorter::Undistort(const std::vector<cv::Point2f>& raw, std::vector<cv::Point2f>& out) const {
  out.resize(raw.size());
  if (raw.empty()) return;
  cv::undistortPoints(raw, out, cv::Mat(CvCameraMatrix(intrinsics_)), cv::Mat(CvDistortion(intrinsics_)), cv::noArray(),
                      cv::Mat(new_camera_matrix_), kPrecise);
}

}  // namespace boomerang::nav

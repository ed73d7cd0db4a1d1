#include "nav/vision/undistorter.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace boomerang::nav {

cv::Matx33d UndistortedCameraMatrix(const CameraIntrinsics& intrinsics, const UndistorterParams& params) {
  const cv::Size size = CvImageSize(intrinsics);
  if (size.width <= 0 || size.height <= 0) throw std::invalid_argument("Undistorter: image size of 0");
  ValidateParams("undistort", params);
  cv::Matx33d m = CvCameraMatrix(intrinsics);
  if (params.alpha >= 0.0) {
    const cv::Mat k(CvCameraMatrix(intrinsics)), d(CvDistortion(intrinsics));
    const cv::Mat n = cv::getOptimalNewCameraMatrix(k, d, size, params.alpha, size);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = n.at<double>(r, c);
    }
  }
  return m;
}

Undistorter::Undistorter(const CameraIntrinsics& intrinsics, const UndistorterParams& params)
    : intrinsics_(intrinsics), params_(params), new_camera_matrix_(UndistortedCameraMatrix(intrinsics, params)) {
  const cv::Mat k(CvCameraMatrix(intrinsics)), d(CvDistortion(intrinsics));
  cv::initUndistortRectifyMap(k, d, cv::Mat(), cv::Mat(new_camera_matrix_), CvImageSize(intrinsics), CV_16SC2, map1_,
                              map2_);
}

void Undistorter::Undistort(const msgs::Image& in, msgs::Image& out) const {
  if (in.pixels.size() != CvImageSize(intrinsics_)) {
    throw std::invalid_argument("Undistorter: frame of " + std::to_string(in.pixels.cols) + "x" +
                                std::to_string(in.pixels.rows) + " px, calibrated for " +
                                std::to_string(intrinsics_.width) + "x" + std::to_string(intrinsics_.height));
  }
  if (out.pixels.data == in.pixels.data) throw std::invalid_argument("Undistorter: in and out share pixels");
  out.t_sample = in.t_sample;
  const double g = params_.border_grey;
  cv::remap(in.pixels, out.pixels, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(g, g, g, g));
}

msgs::Image Undistorter::Undistort(const msgs::Image& in) const {
  msgs::Image out;
  Undistort(in, out);
  return out;
}

}  // namespace boomerang::nav

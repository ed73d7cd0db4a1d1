#pragma once
// Undistorts camera frames (/drone/camera/1 -> /drone/camera/undistort) with maps
// precomputed once (cv::initUndistortRectifyMap); per frame only cv::remap runs, into
// the caller's buffer, so after the first frame nothing is allocated.
#include <opencv2/core.hpp>

#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/undistorter_params.h"
#include "rig/base/msgs/image.h"

namespace boomerang::nav {

// The camera matrix of the undistorted frame `params` ask for (see alpha). Throws
// std::invalid_argument for params out of range or an image size of 0. Undistorter uses
// it; so does a keypoint-only front end, which needs no remap maps.
cv::Matx33d UndistortedCameraMatrix(const CameraIntrinsics& intrinsics, const UndistorterParams& params);

class Undistorter {
 public:
  // Throws std::invalid_argument for params out of range or an image size of 0.
  explicit Undistorter(const CameraIntrinsics& intrinsics, const UndistorterParams& params = {});

  // `in` must have the calibrated image size (std::invalid_argument otherwise); `out`
  // gets the undistorted pixels (its buffer reused) and in's t_sample.
  void Undistort(const msgs::Image& in, msgs::Image& out) const;
  msgs::Image Undistort(const msgs::Image& in) const;

  // The pinhole camera of the undistorted frame (no distortion).
  const cv::Matx33d& new_camera_matrix() const { return new_camera_matrix_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  CameraIntrinsics intrinsics_;
  UndistorterParams params_;
  cv::Matx33d new_camera_matrix_;
  cv::Mat map1_;  // CV_16SC2: integer source pixel
  cv::Mat map2_;  // CV_16UC1: its 1/32-pixel interpolation weights
};

}  // namespace boomerang::nav

#pragma once
// Undistorts keypoint positions instead of whole frames (as ORB-SLAM does): features are
// detected on the raw frame, and only the points kept move to the pinhole frame of the
// undistorter's camera matrix. That skips a full-frame remap per frame. A detection mask
// keeps the field of view of an undistorted frame: it passes the raw pixels whose
// undistorted position lies inside that frame, a margin from its edge.
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/types.hpp>

#include "nav/vision/camera_intrinsics.h"

namespace boomerang::nav {

class KeypointUndistorter {
 public:
  // `new_camera_matrix`: the pinhole camera the points are moved to (Undistorter's).
  // `margin_px`: the band along the undistorted frame's edge the mask leaves out.
  // Throws std::invalid_argument for an image size of 0 or a negative margin.
  KeypointUndistorter(const CameraIntrinsics& intrinsics, const cv::Matx33d& new_camera_matrix, int margin_px);

  // Raw pixel positions to undistorted ones, iterated to 1e-4 px (OpenCV's default of 5
  // iterations leaves ~0.1 px in the corners of a strongly barrelled lens). `out` is
  // resized; nothing else is allocated once it has grown.
  void Undistort(const std::vector<cv::Point2f>& raw, std::vector<cv::Point2f>& out) const;

  // CV_8UC1 of the raw frame's size: 255 where a detection may be, 0 elsewhere.
  const cv::Mat& mask() const { return mask_; }

 private:
  CameraIntrinsics intrinsics_;
  cv::Matx33d new_camera_matrix_;
  cv::Mat mask_;
};

}  // namespace boomerang::nav

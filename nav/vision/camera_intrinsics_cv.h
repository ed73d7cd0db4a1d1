#pragma once
// CameraIntrinsics as OpenCV takes them (the values are copied exactly).
#include <opencv2/core.hpp>

#include "nav/vision/camera_intrinsics.h"

namespace boomerang::nav {

inline cv::Size CvImageSize(const CameraIntrinsics& in) { return {in.width, in.height}; }

inline cv::Matx33d CvCameraMatrix(const CameraIntrinsics& in) {
  cv::Matx33d k;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) k(r, c) = in.camera_matrix(r, c);
  }
  return k;
}

inline cv::Vec<double, 5> CvDistortion(const CameraIntrinsics& in) {
  cv::Vec<double, 5> d;
  for (int i = 0; i < 5; ++i) d[i] = in.distortion[i];
  return d;
}

inline void SetImageSize(CameraIntrinsics& in, cv::Size size) {
  in.width = size.width;
  in.height = size.height;
}

inline void SetCameraMatrix(CameraIntrinsics& in, const cv::Matx33d& k) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) in.camera_matrix(r, c) = k(r, c);
  }
}

inline void SetDistortion(CameraIntrinsics& in, const cv::Vec<double, 5>& d) {
  for (int i = 0; i < 5; ++i) in.distortion[i] = d[i];
}

}  // namespace boomerang::nav

#pragma once
// The cameras the front-end tests look through: the shipped IMX219 at 640 x 480
// (data/cameras/imx219_640x480.yaml), as an ideal pinhole and with its mild barrel.
#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/camera_intrinsics_cv.h"

namespace boomerang::nav::testing {

inline CameraIntrinsics Pinhole640() {
  CameraIntrinsics k;
  SetImageSize(k, cv::Size(640, 480));
  SetCameraMatrix(k, cv::Matx33d(529.62, 0, 319.5, 0, 529.62, 239.5, 0, 0, 1));
  return k;
}

inline CameraIntrinsics Barrel640() {
  CameraIntrinsics k = Pinhole640();
  SetDistortion(k, cv::Vec<double, 5>(-0.18, 0.05, 0.0005, -0.0003, 0.0));
  return k;
}

}  // namespace boomerang::nav::testing

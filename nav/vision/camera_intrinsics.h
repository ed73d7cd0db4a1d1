#pragma once
// A calibrated camera: what calibration finds, the camera file stores and the
// undistorter needs. OpenCV's conventions: pixel centres at integers, u right, v down,
// Brown-Conrady distortion (k1, k2, p1, p2, k3) in normalised image coordinates. Plain
// Eigen types, so a scenario can hold one without OpenCV; camera_intrinsics_cv.h gives
// the OpenCV views the vision code calls OpenCV with.
#include <Eigen/Core>

namespace boomerang::nav {

struct CameraIntrinsics {
  int width = 0;   // px, > 0
  int height = 0;  // px, > 0
  Eigen::Matrix3d camera_matrix = Eigen::Matrix3d::Identity();       // [fx 0 cx; 0 fy cy; 0 0 1], px
  Eigen::Matrix<double, 5, 1> distortion = Eigen::Matrix<double, 5, 1>::Zero();  // k1, k2, p1, p2, k3

  double fx() const { return camera_matrix(0, 0); }
  double fy() const { return camera_matrix(1, 1); }
  double cx() const { return camera_matrix(0, 2); }
  double cy() const { return camera_matrix(1, 2); }
  double k1() const { return distortion[0]; }
  double k2() const { return distortion[1]; }
  double p1() const { return distortion[2]; }
  double p2() const { return distortion[3]; }
  double k3() const { return distortion[4]; }
};

}  // namespace boomerang::nav

#pragma once
// A calibrated camera: what calibration finds, the camera file stores and the
// undistorter needs. OpenCV's conventions: pixel centres at integers, u right, v down,
// Brown-Conrady distortion (k1, k2, p1, p2, k3) in normalised image coordinates. Plain
// Eigen types, so a scenario can hold one without OpenCV; camera_intrinsics_cv.h gives
// the OpenCV views the vision code calls OpenCV with.
#include <Eigen/Core>

#include "rig/base/params.h"

namespace boomerang::nav {

struct CameraIntrinsics {
  int width = 0;                                                                 // px, > 0
  int height = 0;                                                                // px, > 0
  Eigen::Matrix3d camera_matrix = Eigen::Matrix3d::Identity();                   // [fx 0 cx; 0 fy cy; 0 0 1], px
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

  // Derived: the rig gives the nav the scenario's camera as a calibration would (with the
  // scenario's calibration_error); a camera file gives it from a real calibration.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Derived("width", width, "px", Range::Between(1, 8192), "camera.width");
    a->Derived("height", height, "px", Range::Between(1, 8192), "camera.height");
    a->Check(fx() > 0.0 && fy() > 0.0, "fx", "fx and fy must be > 0");
    a->Check(camera_matrix.allFinite() && distortion.allFinite(), "camera_matrix",
             "the camera matrix and the distortion must be finite");
  }
};

}  // namespace boomerang::nav

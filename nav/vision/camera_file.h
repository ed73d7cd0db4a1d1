#pragma once
// The camera file: a calibration written for later runs (and for the renderer's camera
// YAML, which takes fx, fy, cx, cy and the distortion).
//
// OpenCV FileStorage YAML (read and written), the layout of OpenCV's calibration sample:
//   %YAML:1.0
//   image_width: 640
//   image_height: 480
//   camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
//   distortion_coefficients: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [k1, k2, p1, p2, k3]}
//   rms: 0.05        (px; absent or -1 when unknown)
//   views: 24        (optional)
// ROS camera_info YAML (written), camera_calibration_parsers' layout: image_width,
// image_height, camera_name, camera_matrix {rows, cols, data}, distortion_model:
// plumb_bob, distortion_coefficients, rectification_matrix (identity: monocular),
// projection_matrix [K | 0] (the undistorted frame keeps K, as Undistorter does by default).
#include <stdexcept>
#include <string>

#include "nav/vision/camera_intrinsics.h"
#include "rig/base/bad_input.h"

namespace boomerang::nav {

// A camera file that is missing, unreadable or lacks a key; what() names the file and key.
class CameraFileError : public BadInput {
 public:
  using BadInput::BadInput;
};

struct CameraFile {
  CameraIntrinsics intrinsics;
  double rms_px = -1.0;  // RMS reprojection error of the calibration, px; -1 unknown
  int views = 0;         // views the calibration used; 0 unknown
};

// Throws CameraFileError when the file cannot be written.
void WriteCameraFile(const std::string& path, const CameraFile& file);
// Throws CameraFileError naming the file and the missing or malformed key.
CameraFile ReadCameraFile(const std::string& path);

// The ROS camera_info YAML text; numbers in their shortest exact decimal form.
std::string RosCameraInfoYaml(const CameraIntrinsics& intrinsics, const std::string& camera_name);
// Throws CameraFileError when the file cannot be written.
void WriteRosCameraInfo(const std::string& path, const CameraIntrinsics& intrinsics, const std::string& camera_name);

}  // namespace boomerang::nav

#pragma once
// `boomerang calibrate`: the camera's intrinsics from views of a chessboard.
//   boomerang calibrate --synthetic CAMERA.yaml --out OUT.yaml [--board COLSxROWS] [--square M] [--free-k3]
//   boomerang calibrate --images 'GLOB' --board COLSxROWS --square METRES --out OUT.yaml [--free-k3]
// --synthetic renders the rig's chessboard target with the true camera of CAMERA.yaml
// (distortion on) and also prints the error against the true intrinsics. --images reads
// photographs of a printed chessboard (cv::glob; quote the pattern). Both print the RMS
// reprojection error and the intrinsics, and write OUT.yaml (OpenCV FileStorage) and
// OUT.ros.yaml (ROS camera_info layout; OUT minus .yaml/.yml plus .ros.yaml).
#include <iosfwd>
#include <string>

namespace boomerang::tools {

struct CalibrateOptions {
  std::string synthetic;      // camera YAML of the true camera (exclusive with images)
  std::string images;         // glob of photographs
  std::string board = "9x6";  // inner corners, COLSxROWS
  double square_m = 0.025;    // side of one printed square, m (> 0)
  bool free_k3 = false;       // estimate k3 too (default: held at 0)
  std::string out;            // OUT.yaml
  std::string save_frames;    // --synthetic: also write the rendered views as PNGs here (optional)
};

// 0 on success; 2 for bad input (no chessboard in any image, no image matching the glob,
// an unreadable image, bad --board, a bad camera YAML, too few views; message on err);
// 1 when the renderer fails (no EGL).
int RunCalibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& err);
int RunCalibrate(const CalibrateOptions& options);

// The ROS camera_info file written beside OUT.yaml.
std::string RosCameraInfoPath(const std::string& out_yaml);

}  // namespace boomerang::tools

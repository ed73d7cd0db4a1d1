#pragma once
// The undistorted frame's camera matrix and border (nav/vision/undistorter.h).

namespace boomerang::nav {

struct UndistorterParams {
  // Camera matrix of the undistorted frame. < 0: the calibrated one, K (straight lines
  // straight, the same scale at the centre; the corners of a barrel-distorted frame are
  // cropped). [0, 1]: cv::getOptimalNewCameraMatrix's alpha (0 only valid pixels, 1 every
  // source pixel kept).
  double alpha = -1.0;
  // Grey level for output pixels whose source lies outside the frame. [0, 255].
  int border_grey = 0;
};

}  // namespace boomerang::nav

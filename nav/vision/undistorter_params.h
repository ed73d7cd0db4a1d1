#pragma once
// The undistorted frame's camera matrix and border (nav/vision/undistorter.h).

#include "rig/base/params.h"

namespace boomerang::nav {

struct UndistorterParams {
  // Camera matrix of the undistorted frame. < 0: the calibrated one, K (straight lines
  // straight, the same scale at the centre; the corners of a barrel-distorted frame are
  // cropped). [0, 1]: cv::getOptimalNewCameraMatrix's alpha (0 only valid pixels, 1 every
  // source pixel kept). Below 0 every value means K.
  double alpha = -1.0;
  // Grey level for output pixels whose source lies outside the frame.
  int border_grey = 0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("alpha", alpha, "", Range::AtMost(1.0));
    a->Visit("border_grey", border_grey, "grey level", Range::Between(0, 255));
  }
};

}  // namespace boomerang::nav

#pragma once
// /drone/camera/1, /drone/camera/calibration, /drone/camera/undistort: one camera frame.
// (The paper sent sensor_msgs/CompressedImage over ROS-bridge; in-process we pass the
// raw pixels.)
#include <opencv2/core.hpp>

#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

struct Image {
  TimeNs t_sample = 0;  // the middle of the exposure
  cv::Mat pixels;       // CV_8UC3 (BGR) or CV_8UC1, row 0 the top of the image
};

}  // namespace boomerang::msgs

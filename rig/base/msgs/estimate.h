#pragma once
// /drone/nav/estimate: the navigation stack's belief about the vehicle.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

struct NavEstimate {
  TimeNs t_sample = 0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // m, ENU; z is height above take-off
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // m/s, ENU
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();    // m/s^2, ENU, gravity removed
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();  // rad/s, bias-corrected gyro
  bool position_valid = false;                       // horizontal position usable for control
};

}  // namespace boomerang::msgs

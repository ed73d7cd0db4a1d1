#pragma once
// The true state of the vehicle after a physics step. Only the rig, the sensors, the
// renderer and the metrics see this; the navigation stack never does.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "rig/base/msgs/control.h"
#include "rig/base/msgs/time.h"

namespace boomerang::physics {

struct Truth {
  msgs::TimeNs t = 0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // body origin (centre of mass), ENU m; z above the ground plane
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();              // m/s, world frame
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();            // rad/s, body frame
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();              // m/s^2, world frame, over the last step
  Eigen::Vector3d specific_force_B = Eigen::Vector3d::Zero();  // what an ideal accelerometer reads: R_BW (a - g)
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();            // air velocity at the vehicle, steady + turbulence
  std::array<double, msgs::kMotorCount> motor_rpm{};
  bool on_ground = false;  // touching the ground plane
  bool crashed = false;    // latched: hit the ground too hard or tipped over
};

}  // namespace boomerang::physics

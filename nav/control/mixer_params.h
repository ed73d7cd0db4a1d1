#pragma once
// The motor mixer's model of the airframe: motor positions, spins and coefficients
// (nav/control/mixer.h inverts it).
#include <Eigen/Core>
#include <array>
#include <numbers>

#include "rig/base/msgs/control.h"

namespace boomerang::nav {

enum class MixerMode {
  kAdditive,  // the paper: power_i = base +- roll +- pitch +- yaw (inputs in power units)
  kWrench,    // invert the motor model: collective thrust (N) + body torques (N m) -> power
};

enum class TorqueModel {
  kLinear,     // Q = kQ * rpm (the paper)
  kQuadratic,  // Q = kQ2 * rpm^2
};

using MotorPowers = std::array<double, msgs::kMotorCount>;

// Default arm length of the Phantom-class airframe, projected on x and y (m).
inline constexpr double kDefaultArmXY = 0.175 / std::numbers::sqrt2;

struct MixerParams {
  // Motor hub positions in body FLU, m (z is ignored: thrust is along z_B). Default:
  // 0.175 m arms on the diagonals (Phantom class).
  std::array<Eigen::Vector3d, msgs::kMotorCount> p_BM{
      Eigen::Vector3d(kDefaultArmXY, -kDefaultArmXY, 0.0),
      Eigen::Vector3d(-kDefaultArmXY, kDefaultArmXY, 0.0),
      Eigen::Vector3d(kDefaultArmXY, kDefaultArmXY, 0.0),
      Eigen::Vector3d(-kDefaultArmXY, -kDefaultArmXY, 0.0)};
  // +1 CCW seen from above, -1 CW. Each entry must be +1 or -1.
  std::array<int, msgs::kMotorCount> spin{+1, +1, -1, -1};
  // The defaults are physics' Phantom-class airframe (data/airframes/phantom.yaml); the rig
  // should copy the airframe's motor coefficients here so the mixer inverts the real model.
  // kT, N/rpm^2, > 0: 4 kT 7460^2 = 2 * 1.38 kg * g, thrust-to-weight 2, hover power 1/sqrt(2).
  double thrust_coefficient = 1.216e-7;
  TorqueModel torque_model = TorqueModel::kLinear;
  // kQ in N m/rpm (linear) or kQ2 in N m/rpm^2 (quadratic), > 0. Linear default 9.97e-6
  // (about 0.0155 N m per newton of thrust at hover); the quadratic equivalent is 1.891e-9.
  double torque_coefficient = 9.97e-6;
  double max_rpm = 7460.0;  // rpm at power 1, > 0
  MixerMode mode = MixerMode::kWrench;
};

}  // namespace boomerang::nav

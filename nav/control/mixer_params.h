#pragma once
// The motor mixer's model of the airframe: motor positions, spins and coefficients
// (nav/control/mixer.h inverts it).
#include <Eigen/Core>
#include <array>
#include <numbers>

#include "rig/base/msgs/control.h"
#include "rig/base/params.h"

namespace boomerang::nav {

enum class MixerMode {
  kAdditive,  // the paper: power_i = base +- roll +- pitch +- yaw (inputs in power units)
  kWrench,    // invert the motor model: collective thrust (N) + body torques (N m) -> power
};

enum class TorqueModel {
  kLinear,     // Q = kQ * rpm (the paper)
  kQuadratic,  // Q = kQ2 * rpm^2
};

inline const EnumNames<MixerMode> kMixerModeNames = {{"additive", MixerMode::kAdditive},
                                                     {"wrench", MixerMode::kWrench}};

using MotorPowers = std::array<double, msgs::kMotorCount>;

// Default arm length of the Phantom-class airframe, projected on x and y (m).
inline constexpr double kDefaultArmXY = 0.175 / std::numbers::sqrt2;

struct MixerParams {
  // Motor hub positions in body FLU, m (z is ignored: thrust is along z_B). Default:
  // 0.175 m arms on the diagonals (Phantom class).
  std::array<Eigen::Vector3d, msgs::kMotorCount> p_BM{
      Eigen::Vector3d(kDefaultArmXY, -kDefaultArmXY, 0.0), Eigen::Vector3d(-kDefaultArmXY, kDefaultArmXY, 0.0),
      Eigen::Vector3d(kDefaultArmXY, kDefaultArmXY, 0.0), Eigen::Vector3d(-kDefaultArmXY, -kDefaultArmXY, 0.0)};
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

  template <class Archive>
  void Serialize(Archive* a) {
    // The rig copies the airframe's motor model here (the mode is the stabiliser's `mixer`).
    a->Derived("thrust_coefficient", thrust_coefficient, "N/rpm^2", Range::Positive(),
               "airframe.motor.thrust_coefficient_n_per_rpm2");
    a->Derived("torque_coefficient", torque_coefficient, "N m/rpm or N m/rpm^2", Range::Positive(),
               "airframe.motor.torque_coefficient_nm_per_rpm(2)");
    a->Derived("max_rpm", max_rpm, "rpm", Range::Positive(), "airframe.motor.max_rpm");
    bool spins_ok = true, mounts_ok = true;
    for (int i = 0; i < msgs::kMotorCount; ++i) {
      spins_ok = spins_ok && (spin[i] == 1 || spin[i] == -1);
      mounts_ok = mounts_ok && p_BM[i].allFinite();
    }
    a->Check(spins_ok, "spin", "entries must be +1 or -1 (the airframe's motor spins)");
    a->Check(mounts_ok, "p_BM", "must be finite (the airframe's motor positions)");
  }
};

}  // namespace boomerang::nav

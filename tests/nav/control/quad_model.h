#pragma once
// Test-only rigid-body quadrotor (no Bullet): Euler's equations, first-order motor lag,
// thrust kT rpm^2 at each arm, reaction torque from the mixer's torque model. Integrated
// at 1 kHz like the rig's physics. The estimate it hands the controllers is the truth.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "nav/control/mixer.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"

namespace boomerang::nav::test {

struct QuadModelParams {
  double mass_kg = 1.38;
  // Physics' Phantom airframe (data/airframes/phantom.yaml).
  Eigen::Vector3d inertia = Eigen::Vector3d(0.010, 0.011, 0.018);  // kg m^2, principal
  double motor_tau_s = 0.025;
  double gravity = 9.80665;
  MixerParams motors;  // geometry and coefficients (the default is the Phantom class)
};

class QuadModel {
 public:
  explicit QuadModel(const QuadModelParams& p = {}) : p_(p) {
    // Start in hover: every motor at the rpm that holds the weight.
    const double f = p_.mass_kg * p_.gravity / 4.0;
    rpm_.fill(std::sqrt(f / p_.motors.thrust_coefficient));
  }

  void Step(const msgs::MotorCommand& cmd, double dt) {
    const MixerParams& m = p_.motors;
    double thrust = 0.0;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    for (int i = 0; i < msgs::kMotorCount; ++i) {
      const double target = std::clamp(cmd.power[i], 0.0, 1.0) * m.max_rpm;
      rpm_[i] += (target - rpm_[i]) * (dt / (p_.motor_tau_s + dt));  // implicit first-order lag
      const double f = m.thrust_coefficient * rpm_[i] * rpm_[i];
      const double q = m.torque_model == TorqueModel::kLinear ? m.torque_coefficient * rpm_[i]
                                                              : m.torque_coefficient * rpm_[i] * rpm_[i];
      thrust += f;
      torque += Eigen::Vector3d(m.p_BM[i].y() * f, -m.p_BM[i].x() * f, -m.spin[i] * q);
    }
    const Eigen::Matrix3d R = q_.toRotationMatrix();
    const Eigen::Vector3d a = R * Eigen::Vector3d(0, 0, thrust / p_.mass_kg) - Eigen::Vector3d(0, 0, p_.gravity);
    const Eigen::Vector3d& J = p_.inertia;
    const Eigen::Vector3d w_dot =
        (torque - w_.cross(Eigen::Vector3d(J.x() * w_.x(), J.y() * w_.y(), J.z() * w_.z()))).cwiseQuotient(J);
    v_ += a * dt;
    p_W_ += v_ * dt;
    w_ += w_dot * dt;
    const double angle = w_.norm() * dt;
    if (angle > 0.0) q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_.normalized()))).normalized();
    a_ = a;
  }

  msgs::NavEstimate Estimate() const {
    msgs::NavEstimate e;
    e.p_WB = p_W_;
    e.v_WB = v_;
    e.q_WB = q_;
    e.a_WB = a_;
    e.w_WB_B = w_;
    e.position_valid = true;
    return e;
  }

  Eigen::Vector3d p_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();

 private:
  QuadModelParams p_;
  std::array<double, msgs::kMotorCount> rpm_{};
};

}  // namespace boomerang::nav::test

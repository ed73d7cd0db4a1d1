#pragma once
// Test-only point mass flown by tilt (the PtP autopilot's and the position mode's tests):
// the attitude follows the command with a first-order lag and the thrust holds the
// height, so a_horizontal = g * (z_B.xy / z_B.z), plus a constant disturbance (a wind's
// push) if one is set.
#include <Eigen/Core>

#include "nav/control/attitude.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"

namespace boomerang::nav::test {

constexpr double kG = 9.80665;

inline msgs::NavEstimate At(const Eigen::Vector3d& p, double yaw = 0.0) {
  msgs::NavEstimate e;
  e.p_WB = p;
  e.q_WB = FromEulerZyx({0.0, 0.0, yaw});
  e.position_valid = true;
  return e;
}

// Horizontal acceleration that roll/pitch/yaw give at constant height, derived from the
// rotation itself (not from AccelToTilt): thrust axis z_B in W, scaled to hold g.
inline Eigen::Vector2d TiltToAccel(double roll, double pitch, double yaw) {
  const Eigen::Vector3d z = FromEulerZyx({roll, pitch, yaw}) * Eigen::Vector3d::UnitZ();
  return Eigen::Vector2d(z.x(), z.y()) * (kG / z.z());
}

// Point mass flown by tilt: the attitude follows the command with a first-order lag and
// the thrust holds the height, so a_horizontal = g * (z_B.xy / z_B.z).
struct PointMass {
  Eigen::Vector2d disturbance = Eigen::Vector2d::Zero();  // m/s^2
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  double tau_s = 0.15;  // attitude response of the tuned stabiliser, roughly

  void Step(const msgs::AttitudeHeightCommand& c, double dt) {
    roll += (c.roll - roll) * dt / tau_s;
    pitch += (c.pitch - pitch) * dt / tau_s;
    yaw = c.yaw;
    a = TiltToAccel(roll, pitch, yaw) + disturbance;
    v += a * dt;
    p += v * dt;
  }
  msgs::NavEstimate Estimate() const {
    msgs::NavEstimate e = At(Eigen::Vector3d(p.x(), p.y(), 0.0), yaw);
    e.v_WB << v, 0.0;
    e.a_WB << a, 0.0;
    return e;
  }
};

}  // namespace boomerang::nav::test

#pragma once
// Euler angles the controllers speak: ZYX (yaw about world z, then pitch about the new y,
// then roll about body x), body FLU, world ENU. Positive pitch tilts the nose down,
// positive roll lowers the right (-y) side.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boomerang::nav {

struct EulerZyx {
  double roll = 0.0;   // rad, (-pi, pi]
  double pitch = 0.0;  // rad, [-pi/2, pi/2]
  double yaw = 0.0;    // rad, (-pi, pi]
};

EulerZyx ToEulerZyx(const Eigen::Quaterniond& q_WB);
// ToEulerZyx(q_WB).yaw alone, bit for bit, without the roll and pitch it would not use.
double YawZyx(const Eigen::Quaterniond& q_WB);
Eigen::Quaterniond FromEulerZyx(const EulerZyx& e);

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

// Cosine of the angle between body z and world z (1 when level).
double CosTilt(const Eigen::Quaterniond& q_WB);

// ToEulerZyx and CosTilt of one quaternion, normalised once: the same bits as the two
// calls, for the stabiliser that needs both at every step.
struct EulerTilt {
  EulerZyx euler;
  double cos_tilt = 1.0;
};
EulerTilt ToEulerZyxAndCosTilt(const Eigen::Quaterniond& q_WB);

}  // namespace boomerang::nav

#include "nav/control/attitude.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace boomerang::nav {

namespace {
EulerZyx EulerOf(const Eigen::Matrix3d& R) {
  EulerZyx e;
  e.roll = std::atan2(R(2, 1), R(2, 2));
  e.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  e.yaw = std::atan2(R(1, 0), R(0, 0));
  return e;
}
}  // namespace

EulerZyx ToEulerZyx(const Eigen::Quaterniond& q_WB) { return EulerOf(q_WB.normalized().toRotationMatrix()); }

double YawZyx(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

EulerTilt ToEulerZyxAndCosTilt(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  return {EulerOf(R), R(2, 2)};
}

Eigen::Quaterniond FromEulerZyx(const EulerZyx& e) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX()));
}

double WrapAngle(double a) {
  // Already inside: remainder(a, 2 pi) is a itself (exactly; at a = pi the tie goes to the
  // even quotient 0). Saves the libm call, which also saves and restores the FP environment.
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::remainder(a, kTwoPi);  // [-pi, pi]
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

double CosTilt(const Eigen::Quaterniond& q_WB) { return q_WB.normalized().toRotationMatrix()(2, 2); }

}  // namespace boomerang::nav

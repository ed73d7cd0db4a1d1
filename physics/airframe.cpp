#include "physics/airframe.h"

#include <cmath>

namespace boomerang::physics {

std::string_view FrameLayoutName(FrameLayout layout) { return NameOf(kFrameLayoutNames, layout); }

std::optional<FrameLayout> FrameLayoutFromName(std::string_view name) { return ValueOf(kFrameLayoutNames, name); }

MotorMounts MotorMountsFor(const AirframeParams& airframe) {
  const double a = airframe.arm_length_m * std::sqrt(0.5);  // the x and y offset on a 45 degree arm
  MotorMounts mounts;
  mounts[0] = {Eigen::Vector3d(a, -a, 0.0), +1};   // front-right, CCW
  mounts[1] = {Eigen::Vector3d(-a, a, 0.0), +1};   // rear-left, CCW
  mounts[2] = {Eigen::Vector3d(a, a, 0.0), -1};    // front-left, CW
  mounts[3] = {Eigen::Vector3d(-a, -a, 0.0), -1};  // rear-right, CW
  return mounts;
}

double HoverPower(const AirframeParams& airframe, double gravity_mps2) {
  const MotorParams& m = airframe.motor;
  const double rpm = std::sqrt(airframe.mass_kg * gravity_mps2 / (msgs::kMotorCount * m.thrust_coefficient_n_per_rpm2));
  return (rpm - m.idle_rpm) / (m.max_rpm - m.idle_rpm);
}

double ThrustToWeight(const AirframeParams& airframe, double gravity_mps2) {
  const MotorParams& m = airframe.motor;
  return msgs::kMotorCount * m.thrust_coefficient_n_per_rpm2 * m.max_rpm * m.max_rpm /
         (airframe.mass_kg * gravity_mps2);
}

}  // namespace boomerang::physics

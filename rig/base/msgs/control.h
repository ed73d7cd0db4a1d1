#pragma once
// Control messages between the nav layers and the motors.
#include <Eigen/Core>
#include <array>
#include <limits>

#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

constexpr int kMotorCount = 4;

// /drone/motors: per-motor power command, 0..1 (the paper's "motor power").
struct MotorCommand {
  TimeNs t_sample = 0;
  std::array<double, kMotorCount> power{};
};

// /drone/control: the paper packs the attitude/height command into a
// geometry_msgs/Quaternion. Packing: x = roll, y = pitch, z = yaw (rad), w = height (m,
// above the take-off point).
struct AttitudeHeightCommand {
  TimeNs t_sample = 0;
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
  double height_m = 0.0;
  // Cap on the collective thrust over the hover thrust; +inf: none (the mission's
  // ground-contact ramp while landing).
  double max_thrust_ratio = std::numeric_limits<double>::infinity();
  // The vehicle may have landed (the mission's touchdown test holds, not yet confirmed):
  // the attitude loops hold their integrals, as PX4 freezes its rate integrators then.
  bool maybe_landed = false;
  // Stabilized (manual) flight: the collective thrust over the hover thrust, flown
  // directly instead of the height loops; NaN (every automatic command): the height loops.
  double collective_ratio = std::numeric_limits<double>::quiet_NaN();
};

// A stamped 3-vector: /drone/rotation (roll, pitch, yaw in rad),
// /drone/position (ENU m, only with a GPS fix), /drone/position/destination (ENU m).
struct Vector3Stamped {
  TimeNs t_sample = 0;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::msgs

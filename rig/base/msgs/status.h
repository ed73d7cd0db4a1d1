#pragma once
// /drone/status/drone and /drone/status/ros: one byte each, as in the paper's Table 3.
#include <cstdint>

#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

// What the vehicle reports about itself.
enum class VehicleState : std::uint8_t { kDisarmed = 0, kArmed = 1, kAirborne = 2, kLanded = 3, kCrashed = 4 };

// What the navigation stack is doing (the mission mode).
enum class NavState : std::uint8_t {
  kIdle = 0,
  kTakeoff = 1,
  kOutbound = 2,
  kHold = 3,
  kReturn = 4,
  kDescend = 5,
  kLanded = 6,
  kAborted = 7,
};

const char* ToString(NavState s);
const char* ToString(VehicleState s);

struct VehicleStatus {
  TimeNs t_sample = 0;
  VehicleState state = VehicleState::kDisarmed;
};

struct NavStatus {
  TimeNs t_sample = 0;
  NavState state = NavState::kIdle;
};

}  // namespace boomerang::msgs

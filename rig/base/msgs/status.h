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
  // Flown by the pilot's sticks in the RC mode of the same name (PX4's Stabilized,
  // Altitude and Position modes), before the mission takes over.
  kStabilized = 8,
  kAltitude = 9,
  kPosition = 10,
};

// The pilot flies (the three manual modes).
constexpr bool IsManual(NavState s) {
  return s == NavState::kStabilized || s == NavState::kAltitude || s == NavState::kPosition;
}

// Why the mission is landing where it is (kNone: it has not decided to land). kHome is
// the planned end; the others land short of home on purpose (summary.json's `ending`).
enum class LandingReason : std::uint8_t {
  kNone = 0,
  kHome = 1,       // back over the take-off point
  kRouteEnd = 2,   // end_action: land, at the route's last waypoint
  kNoRoute = 3,    // a mission with no route lands where it took off to
  kJamHold = 4,    // on_jam: hold, and the hold ran out
  kTimeLimit = 5,  // max_mission_s reached
  kWind = 6,       // the headway guard: no progress toward the target against the wind
  kLost = 7,       // the lost-position failsafe: no fix came back to support the estimate
  kSensor = 8,     // the sensor failsafe: a sensor the flight cannot do without failed
  kMotor = 9,      // the motor failsafe: a motor lost thrust
};

const char* ToString(NavState s);
// home, route_end, no_route, jam_hold, time_limit, wind, lost, sensor, motor; "" for kNone.
const char* ToString(LandingReason r);
const char* ToString(VehicleState s);

// /drone/status/drone. The paper's byte is the state; the rig adds what the companion
// cannot know from its own side of the link: the RC link (its receiver is wired to the
// flight controller), whether the FC's command-loss failsafe has taken over, and the
// collective thrust (the mission's touchdown test needs it). On the wire: 3 bytes.
struct VehicleStatus {
  TimeNs t_sample = 0;
  VehicleState state = VehicleState::kDisarmed;
  bool rc_link_ok = false;
  bool return_home_switch = false;
  bool command_failsafe = false;  // no valid /drone/control for the configured time
  // The FC's motor monitor (nav/integrity/motor_monitor.h, on its own stabiliser's
  // commands): a motor not giving its thrust, and which (-1: none).
  bool motor_failing = false;
  int failing_motor = -1;
  double thrust_ratio = 0.0;  // collective thrust over the hover thrust
};

// The nav's judgement of its own estimate (nav/integrity/nav_health.h).
enum class NavHealthState : std::uint8_t { kHealthy = 0, kDegraded = 1, kLost = 2 };
const char* ToString(NavHealthState s);  // healthy, degraded, lost

// /drone/status/ros: the mission mode and the nav's health (one UInt8 on the wire, as in
// the paper: the mode in its low five bits, the health in the next two). The flight
// controller arms on the mode: its motors may spin while the mission is between take-off
// and touchdown.
struct NavStatus {
  TimeNs t_sample = 0;
  NavState state = NavState::kIdle;
  NavHealthState health = NavHealthState::kHealthy;
};

// The mission modes in which the motors may spin.
constexpr bool MotorsEnabledIn(NavState s) {
  return s == NavState::kTakeoff || s == NavState::kOutbound || s == NavState::kHold || s == NavState::kReturn ||
         s == NavState::kDescend || IsManual(s);
}

}  // namespace boomerang::msgs

#include "rig/base/msgs/status.h"

#include "rig/base/msgs/nav_report.h"

namespace boomerang::msgs {

const char* ToString(NavHealthState s) {
  switch (s) {
    case NavHealthState::kHealthy:
      return "healthy";
    case NavHealthState::kDegraded:
      return "degraded";
    case NavHealthState::kLost:
      return "lost";
  }
  return "?";
}

const char* ToString(LandingReason r) {
  switch (r) {
    case LandingReason::kNone:
      return "";
    case LandingReason::kHome:
      return "home";
    case LandingReason::kRouteEnd:
      return "route_end";
    case LandingReason::kNoRoute:
      return "no_route";
    case LandingReason::kJamHold:
      return "jam_hold";
    case LandingReason::kTimeLimit:
      return "time_limit";
    case LandingReason::kWind:
      return "wind";
    case LandingReason::kLost:
      return "lost";
  }
  return "?";
}

const char* ToString(NavState s) {
  switch (s) {
    case NavState::kIdle:
      return "idle";
    case NavState::kTakeoff:
      return "takeoff";
    case NavState::kOutbound:
      return "outbound";
    case NavState::kHold:
      return "hold";
    case NavState::kReturn:
      return "return";
    case NavState::kDescend:
      return "descend";
    case NavState::kLanded:
      return "landed";
    case NavState::kAborted:
      return "aborted";
  }
  return "unknown";
}

const char* ToString(VehicleState s) {
  switch (s) {
    case VehicleState::kDisarmed:
      return "disarmed";
    case VehicleState::kArmed:
      return "armed";
    case VehicleState::kAirborne:
      return "airborne";
    case VehicleState::kLanded:
      return "landed";
    case VehicleState::kCrashed:
      return "crashed";
  }
  return "unknown";
}

}  // namespace boomerang::msgs

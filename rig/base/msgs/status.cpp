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

const char* NavCheckName(std::uint32_t bit) {
  switch (bit) {
    case kCheckSigmaLost:
      return "horizontal sigma past the lost bound";
    case kCheckSigmaDegraded:
      return "horizontal sigma past the degraded bound";
    case kCheckUnaided:
      return "no horizontal aiding";
    case kCheckUnfixed:
      return "no position fix";
    case kCheckNisInconsistent:
      return "map fixes inconsistent";
    case kCheckImuStuck:
      return "IMU stuck";
    case kCheckBaroStuck:
      return "barometer stuck";
    case kCheckMagStuck:
      return "magnetometer stuck";
    case kCheckImuSilent:
      return "IMU silent";
    case kCheckBaroSilent:
      return "barometer silent";
    case kCheckMagSilent:
      return "magnetometer silent";
    case kCheckGyroBias:
      return "gyro bias implausible";
    case kCheckAccelBias:
      return "accelerometer bias implausible";
    case kCheckBaroInconsistent:
      return "barometer inconsistent";
    case kCheckGpsInconsistent:
      return "GPS inconsistent";
    case kCheckMagImplausible:
      return "magnetometer implausible";
    case kCheckCameraFrozen:
      return "camera frozen";
    case kCheckCameraBlind:
      return "camera blind";
    case kCheckMotor:
      return "motor failing";
    case kCheckOdometryInconsistent:
      return "odometry inconsistent";
    case kCheckMagInconsistent:
      return "magnetometer inconsistent";
    case kCheckCameraSilent:
      return "camera silent";
    case kCheckCameraExposure:
      return "camera exposure";
    case kCheckGyroNoisy:
      return "gyro noisy";
    case kCheckAccelNoisy:
      return "accelerometer noisy";
    case kCheckHeightScale:
      return "height disagrees with the camera";
    case kCheckImuIntermittent:
      return "IMU intermittent";
    default:
      return "?";
  }
}

std::string NavCheckNames(std::uint32_t bits) {
  std::string names;
  for (int i = 0; i < kCheckCount; ++i) {
    const std::uint32_t bit = 1u << i;
    if (!(bits & bit)) continue;
    if (!names.empty()) names += "; ";
    names += NavCheckName(bit);
  }
  return names;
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
    case LandingReason::kSensor:
      return "sensor";
    case LandingReason::kMotor:
      return "motor";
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
    case NavState::kStabilized:
      return "stabilized";
    case NavState::kAltitude:
      return "altitude";
    case NavState::kPosition:
      return "position";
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

#pragma once
// What the navigation stack reports about itself, for whoever watches it fly (a ground
// station; here the rig's recorder and metrics, which judge it against truth):
//   NavTelemetry       at any step: the estimate, the mode, where it is going
//   VisionFrameReport  per camera frame: what the vision made of it (vision.csv)
//   NavReport          at the end: the filter's counters, the vision's statistics,
//                      the ground map's points, the mission's events
// Positions are in the nav's own world frame W (see NavFrameOrigin), like NavEstimate's.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/status.h"
#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

// Where the origin of the nav's horizontal frame lies. Heights are always above the
// take-off point.
enum class NavFrameOrigin : std::uint8_t {
  kTakeoff = 0,  // no GPS fix yet (or never one): the take-off point
  kGps = 1,      // the GPS's ENU origin, once a fix has been fused
};

// The integrity monitor's checks, a bit each; NavHealth::checks holds those failing.
enum NavCheck : std::uint32_t {
  kCheckSigmaLost = 1u << 0,        // horizontal sigma past the lost bound
  kCheckSigmaDegraded = 1u << 1,    // ... past the degraded bound
  kCheckUnaided = 1u << 2,          // no horizontal aiding of any kind for too long
  kCheckUnfixed = 1u << 3,          // no position fix for too long
  kCheckNisInconsistent = 1u << 4,  // map fixes' mean NIS past its bound
  kCheckImuStuck = 1u << 5,         // the IMU repeats itself bit for bit
  kCheckBaroStuck = 1u << 6,
  kCheckMagStuck = 1u << 7,
  kCheckImuSilent = 1u << 8,  // no IMU sample for too long
  kCheckBaroSilent = 1u << 9,
  kCheckMagSilent = 1u << 10,
  kCheckGyroBias = 1u << 11,              // the filter's gyro bias estimate implausibly large
  kCheckAccelBias = 1u << 12,             // ... its accelerometer bias estimate
  kCheckBaroInconsistent = 1u << 13,      // the filter keeps refusing the barometer
  kCheckGpsInconsistent = 1u << 14,       // ... the GPS
  kCheckMagImplausible = 1u << 15,        // the field's strength far from the one at take-off
  kCheckCameraFrozen = 1u << 16,          // frames repeat bit for bit
  kCheckCameraBlind = 1u << 17,           // frames without features, one after another
  kCheckMotor = 1u << 18,                 // a motor not giving the thrust asked of it
  kCheckOdometryInconsistent = 1u << 19,  // the filter keeps refusing the visual odometry
  kCheckMagInconsistent = 1u << 20,       // ... the magnetometer's heading
  kCheckCameraSilent = 1u << 21,          // no frame for too long
  kCheckCameraExposure = 1u << 22,        // frames too dark or too bright, one after another
  kCheckGyroNoisy = 1u << 23,             // the gyro far noisier than any working one
  kCheckAccelNoisy = 1u << 24,            // ... the accelerometer
  kCheckHeightScale = 1u << 25,           // the map's scale says the height is wrong
  kCheckImuIntermittent = 1u << 26,       // IMU samples missing, again and again
  kCheckCount = 27,
};
// "IMU stuck", "barometer silent", ...: the name of one check bit.
const char* NavCheckName(std::uint32_t bit);
// The names of the set bits, "; " between them (allocates: not for the hot path).
std::string NavCheckNames(std::uint32_t bits);

struct NavHealth {
  NavHealthState state = NavHealthState::kHealthy;
  std::string reason;        // why not healthy ("" when healthy), e.g. "no position fix for 12.0 s"
  std::uint32_t checks = 0;  // the NavCheck bits failing now
};

// /drone/nav/telemetry: the nav's state at the step it is read.
struct NavTelemetry {
  TimeNs t_sample = 0;
  NavEstimate estimate;
  NavState mode = NavState::kIdle;
  Eigen::Vector3d destination_W = Eigen::Vector3d::Zero();  // the mission's target; z = height above take-off
  Eigen::Vector2d home_W = Eigen::Vector2d::Zero();         // the take-off point as the nav believes it
  bool gps_trusted = false;                                 // a fix the nav believes (a fix, and not caught spoofing)
  bool jammed = false;  // the mission has declared the links jammed (or the GPS spoofed)
  NavFrameOrigin frame_origin = NavFrameOrigin::kTakeoff;
  LandingReason landing = LandingReason::kNone;  // why it is landing where it is, once it is
  NavHealthState health = NavHealthState::kHealthy;
};

// What happened to one camera frame in the nav's vision.
struct VisionFrameReport {
  TimeNs t = 0;
  bool flying = false;  // high enough to see the ground
  bool gps_good = false;
  int features = 0;
  bool localised = false;     // a map fix was attempted
  bool fix_accepted = false;  // ... passed the quality test
  bool fix_fused = false;     // ... and the filter took it (or was reset to it)
  int matches = 0;
  int inliers = 0;
  std::string reason;     // why the fix was refused, or why the frame went unused
  bool odometry = false;  // an odometry velocity was fused
  // The work the frame cost (what the companion's compute model charges for):
  bool processed = false;         // the front end ran (prepare, detect, describe)
  int keypoints = 0;              // detected and described
  std::int64_t comparisons = 0;   // descriptor distances computed against the map
  bool odometry_tracked = false;  // matched against the odometry keyframe
  bool repeated = false;          // bit for bit the previous frame (of a textured image): frozen
  double mean_dn = 0.0;           // its brightness, grey levels 0-255 (a sparse grid)
  double contrast_dn = 0.0;       // ... and its contrast (their standard deviation)
  // The map alignment's scale when it had the inliers of a fix (whatever its scale): the
  // ratio of the true height to the one the features were projected with. 0: none.
  double fix_scale = 0.0;
};

// Counters of what the error-state filter did with its inputs.
struct FilterCounters {
  std::int64_t imu_predicted = 0;
  std::int64_t imu_dropped = 0;  // not newer than the previous sample
  std::int64_t gps_position_accepted = 0;
  std::int64_t gps_position_rejected = 0;
  std::int64_t gps_velocity_accepted = 0;
  std::int64_t gps_velocity_rejected = 0;
  std::int64_t gps_resets = 0;
  std::int64_t baro_accepted = 0;
  std::int64_t baro_rejected = 0;
  std::int64_t baro_resets = 0;
  std::int64_t accel_clipped_steps = 0;  // filter steps with a clipped accelerometer axis
  std::int64_t mag_accepted = 0;
  std::int64_t mag_rejected = 0;
  std::int64_t position2d_accepted = 0;
  std::int64_t position2d_rejected = 0;
  std::int64_t position2d_resets = 0;
  std::int64_t velocity2d_accepted = 0;
  std::int64_t velocity2d_rejected = 0;
  std::int64_t yaw_accepted = 0;
  std::int64_t yaw_rejected = 0;
  std::int64_t zero_velocity_updates = 0;
  std::int64_t too_old = 0;  // measurements skipped for age
};

// The camera navigation's running totals.
struct VisionStats {
  std::int64_t frames = 0;              // frames received
  std::int64_t frames_flying = 0;       // ... processed, above the front end's least height
  std::int64_t frames_without_gps = 0;  // ... of those, with no (trusted) GPS
  std::int64_t fixes_without_gps = 0;   // ... of those, with a map fix the filter took
  std::int64_t map_fixes = 0;           // accepted map fixes (with or without GPS)
  std::int64_t map_fixes_refused = 0;   // refused by the localiser's quality test
  std::int64_t filter_refusals = 0;     // accepted fixes the filter's gate refused
  std::int64_t resets = 0;
  std::int64_t odometry_fixes = 0;
  std::int64_t map_inserts = 0;       // points offered to the map
  double spoof_detected_at_s = -1.0;  // when the GPS was caught lying, -1 = never
};

// The size of the ground map.
struct MapStats {
  std::size_t cells = 0;
  std::size_t points = 0;
  std::size_t bytes = 0;  // memory held by cells and points (estimate)
};

// A change of the mission's mode, and why.
struct MissionEvent {
  TimeNs t = 0;
  NavState from = NavState::kIdle;
  NavState to = NavState::kIdle;
  std::string reason;
};

// The nav's account of a flight, asked for once at its end.
struct NavReport {
  FilterCounters filter;
  std::vector<MissionEvent> events;
  bool has_vision = false;  // the camera's navigation ran (the rest is empty otherwise)
  VisionStats vision;
  MapStats map;
  std::vector<Eigen::Vector2d> map_points_W;               // every ground-map point, nav frame, cell by cell
  NavFrameOrigin frame_origin = NavFrameOrigin::kTakeoff;  // of map_points_W
};

}  // namespace boomerang::msgs

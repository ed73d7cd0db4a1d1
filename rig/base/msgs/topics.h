#pragma once
// Topic names: the paper's Table 3, plus the topics the rig adds (docs/architecture.md).
namespace boomerang::msgs::topics {

inline constexpr const char* kStatusDrone = "/drone/status/drone";
inline constexpr const char* kStatusRos = "/drone/status/ros";
inline constexpr const char* kCamera = "/drone/camera/1";
inline constexpr const char* kCameraCalibration = "/drone/camera/calibration";
inline constexpr const char* kCameraUndistort = "/drone/camera/undistort";
inline constexpr const char* kBarometer = "/drone/barometer";
inline constexpr const char* kRotation = "/drone/rotation";
inline constexpr const char* kPosition = "/drone/position";
inline constexpr const char* kDestination = "/drone/position/destination";
inline constexpr const char* kControl = "/drone/control";
inline constexpr const char* kImu = "/drone/imu";
inline constexpr const char* kMagnetometer = "/drone/magnetometer";
inline constexpr const char* kGpsFix = "/drone/gps/fix";
inline constexpr const char* kRc = "/drone/rc";
inline constexpr const char* kNavEstimate = "/drone/nav/estimate";
inline constexpr const char* kMotors = "/drone/motors";

}  // namespace boomerang::msgs::topics

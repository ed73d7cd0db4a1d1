#pragma once
// The serialised sizes (payload bytes, without rosserial's 8-byte frame) of the messages
// that cross the serial link. ROS serialisation is little-endian and packed, no padding
// and no field names: a size is the sum of its fields'. A stamp is ROS time, uint32 sec +
// uint32 nsec = 8 B. geometry_msgs' fields are float64, as the paper's messages are; the
// rig's own compact messages use float32 where the sensor's resolution allows.
namespace boomerang::link::wire {

inline constexpr int kRosTimeBytes = 8;
inline constexpr int kFloat64Bytes = 8;
inline constexpr int kFloat32Bytes = 4;
inline constexpr int kVector3Bytes = 3 * kFloat64Bytes;     // geometry_msgs/Vector3: x, y, z
inline constexpr int kQuaternionBytes = 4 * kFloat64Bytes;  // geometry_msgs/Quaternion: x, y, z, w

// /drone/control, companion -> FC (AttitudeHeightCommand): the paper's
// geometry_msgs/Quaternion (x roll, y pitch, z yaw, w height: 32) + max_thrust_ratio
// float32 (4; +inf for none) + flags uint8 (1; bit 0 maybe_landed). No stamp: the FC
// times a command by its arrival.
inline constexpr int kControlBytes = kQuaternionBytes + kFloat32Bytes + 1;  // 37

// /drone/status/drone, FC -> companion (VehicleStatus): state uint8 + flags uint8 (rc_link_ok,
// return_home_switch, command_failsafe, motor_failing, and the failing motor in bits 4-5)
// + thrust uint8 (percent of hover, 0..255).
inline constexpr int kVehicleStatusBytes = 3;

// /drone/status/ros, companion -> FC (NavStatus): the mission mode, std_msgs/UInt8 as in
// the paper, with the nav's health in bits 5-6 of the same byte.
inline constexpr int kNavStatusBytes = 1;

// /drone/barometer, FC -> companion (BaroSample): stamp (8) + pressure uint32 Pa (4), the
// paper's unsigned integer.
inline constexpr int kBarometerBytes = kRosTimeBytes + 4;  // 12

// /drone/magnetometer, FC -> companion (MagSample): stamp (8) + field x, y, z float32 in
// tesla (12; float32's 24 bits are far finer than the sensor's noise).
inline constexpr int kMagnetometerBytes = kRosTimeBytes + 3 * kFloat32Bytes;  // 20

// /drone/rotation, FC -> companion: stamp (8) + geometry_msgs/Vector3 roll, pitch, yaw
// in rad (24).
inline constexpr int kRotationBytes = kRosTimeBytes + kVector3Bytes;  // 32

// /drone/position, FC -> companion (the GPS fix as the FC forwards it): stamp (8) +
// has_fix uint8 (1) + p_W float64 x3 in m (24: float32 would round ENU metres at 10 km to
// 1 mm, but the paper's are float64) + v_W float32 x3 in m/s (12) + horizontal and vertical
// accuracy float32 in m (8) + satellites uint8 (1).
inline constexpr int kPositionBytes =
    kRosTimeBytes + 1 + 3 * kFloat64Bytes + 3 * kFloat32Bytes + 2 * kFloat32Bytes + 1;  // 54

// /drone/rc, FC -> companion, forwarded once a pilot flies (RcFrame): stamp (8) + the
// four sticks int16 in -1000..1000 (8, MAVLink MANUAL_CONTROL's scale) + mode and flags
// uint8 (1: mode in bits 0-1, link_ok, return_home_switch).
inline constexpr int kRcBytes = kRosTimeBytes + 4 * 2 + 1;  // 17

// /drone/imu, would be FC -> companion (ImuSample): stamp (8) + specific force and rate
// float32 x6 (24) + accel_clipped uint8 (1). It does not cross: at 1 kHz its 41-byte
// frames need 41 kB/s, over three times a 115200-baud UART; it is here for the budget.
inline constexpr int kImuBytes = kRosTimeBytes + 6 * kFloat32Bytes + 1;  // 33

static_assert(kControlBytes == 37 && kBarometerBytes == 12 && kMagnetometerBytes == 20 && kRotationBytes == 32 &&
              kPositionBytes == 54 && kImuBytes == 33 && kRcBytes == 17);

}  // namespace boomerang::link::wire

#pragma once
// Sensor messages. Each carries t_sample: the sim time at which it was measured,
// not when it was delivered. Body frame B is FLU, world W is ENU.
#include <Eigen/Core>
#include <cstdint>

#include "rig/base/msgs/time.h"

namespace boomerang::msgs {

// /drone/imu: accelerometer specific force and gyroscope rate, both in the body frame.
struct ImuSample {
  TimeNs t_sample = 0;
  Eigen::Vector3d specific_force_B = Eigen::Vector3d::Zero();  // m/s^2 (reads +g up at rest)
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();            // rad/s
  // Bit i set: accelerometer axis i read at its full-scale limit, so the true specific
  // force was at least that large (PX4's sensor_combined.accelerometer_clipping). A hard
  // touchdown clips for a tick: the velocity change it hides is unknown.
  std::uint8_t accel_clipped = 0;
};

// /drone/magnetometer: Earth's field in the body frame.
struct MagSample {
  TimeNs t_sample = 0;
  Eigen::Vector3d field_B = Eigen::Vector3d::Zero();  // tesla
};

// /drone/barometer: static pressure, an unsigned integer in Pa as in the paper's Table 3.
struct BaroSample {
  TimeNs t_sample = 0;
  std::uint32_t pressure_pa = 0;
};

// /drone/gps/fix: GNSS solution in the local ENU frame whose origin is the scenario's
// geodetic origin. Without a fix the position and velocity fields are meaningless.
struct GpsFix {
  TimeNs t_sample = 0;
  bool has_fix = false;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, ENU
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // m/s, ENU
  double horizontal_accuracy_m = 0.0;             // 1-sigma
  double vertical_accuracy_m = 0.0;               // 1-sigma
  std::uint8_t satellites = 0;
};

// The flight modes a pilot selects on the RC's mode switch (PX4's Stabilized, Altitude,
// Position). kAuto: no pilot, the mission flies (the planned route).
enum class ManualMode : std::uint8_t { kAuto = 0, kStabilized = 1, kAltitude = 2, kPosition = 3 };

// /drone/rc: the radio-control link: the four sticks, normalised like PX4's
// manual_control_setpoint (roll, pitch, yaw in -1..1, right / nose down / clockwise
// positive; throttle -1..1, the centre being the hover in the assisted modes), the mode
// switch and the return-home switch. link_ok is false once the jammer takes the link away.
struct RcFrame {
  TimeNs t_sample = 0;
  bool link_ok = false;
  bool return_home_switch = false;
  double roll = 0.0, pitch = 0.0, yaw = 0.0, throttle = 0.0;
  ManualMode mode = ManualMode::kAuto;
};

}  // namespace boomerang::msgs

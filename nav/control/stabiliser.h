#pragma once
// The paper's stabiliser: nine PIDs. Roll, pitch and yaw are each an angle loop over an
// angular-rate loop; height is a position loop over a speed loop over an acceleration
// loop. The mixer turns the rate-loop outputs and the collective into motor powers.
//
//   cmd.roll  -> [roll_angle]  -> rate sp -> [roll_rate]  -> roll  -+
//   cmd.pitch -> [pitch_angle] -> rate sp -> [pitch_rate] -> pitch -+-> mixer -> power[4]
//   cmd.yaw   -> [yaw_angle]   -> rate sp -> [yaw_rate]   -> yaw   -+
//   cmd.h -> [height_position] -> speed sp -> [height_speed] -> accel sp
//         -> [height_accel] (+ feed-forward) -> collective ------+
//
// Each PID works in its own input units (angle_scale etc. say how many per SI unit), so
// the paper's degree-based gains run unchanged.
#include "nav/control/mixer.h"
#include "nav/control/pid.h"
#include "nav/control/stabiliser_params.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

// Intermediate values of the last Update, for logs and tests.
struct StabiliserDebug {
  Eigen::Vector3d rate_setpoint = Eigen::Vector3d::Zero();    // rate-loop input units
  Eigen::Vector3d attitude_output = Eigen::Vector3d::Zero();  // rate-loop outputs (roll, pitch, yaw)
  double speed_setpoint = 0.0;                                // speed units
  double accel_setpoint = 0.0;                                // accel units
  double collective = 0.0;                                    // accel-loop output incl. feed-forward
  double base_power = 0.0;                                    // additive mode
  double thrust_n = 0.0;                                      // wrench mode
  double roll_pitch_scale = 1.0;
};

class Stabiliser {
 public:
  explicit Stabiliser(const StabiliserParams& params);

  // One control step. Uses only the estimate's q_WB, w_WB_B, p_WB.z (height), v_WB.z and
  // a_WB.z. The command's roll/pitch/yaw are ZYX Euler angles (rad), height_m in m;
  // max_thrust_ratio caps the collective at that fraction of the hover thrust, and,
  // below 1, scales the torques by it too; maybe_landed holds the attitude integrals.
  msgs::MotorCommand Update(const msgs::NavEstimate& est, const msgs::AttitudeHeightCommand& cmd, msgs::TimeNs t);

  // Clears all nine PIDs (integrals and derivative memory) and the yaw unwrapping.
  void Reset();

  const StabiliserParams& params() const { return params_; }
  const Mixer& mixer() const { return mixer_; }
  const StabiliserDebug& debug() const { return debug_; }
  double dt() const { return dt_; }

 private:
  StabiliserParams params_;
  Mixer mixer_;
  double dt_;
  double hover_thrust_n_;
  Pid roll_angle_, roll_rate_, pitch_angle_, pitch_rate_, yaw_angle_, yaw_rate_;
  Pid height_position_, height_speed_, height_accel_;
  bool has_yaw_ = false;
  double yaw_prev_ = 0.0;        // rad, wrapped
  double yaw_continuous_ = 0.0;  // rad, unwrapped (so derivative-on-measurement never jumps 2 pi)
  double yaw_lambda_ = 0.0;      // the mixer's last yaw solution, where its next one starts
  StabiliserDebug debug_;
};

}  // namespace boomerang::nav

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
#include "rig/msgs/control.h"
#include "rig/msgs/estimate.h"
#include "rig/msgs/time.h"

namespace boomerang::nav {

struct StabiliserParams {
  PidParams roll_angle;       // in: roll (angle units), out: roll-rate setpoint (rate units)
  PidParams roll_rate;        // in: roll rate (rate units), out: roll command (see attitude_output_scale)
  PidParams pitch_angle;
  PidParams pitch_rate;
  PidParams yaw_angle;        // the yaw error is wrapped to (-pi, pi] before scaling
  PidParams yaw_rate;
  PidParams height_position;  // in: height (height units), out: climb-speed setpoint (speed units)
  PidParams height_speed;     // in: climb speed (speed units), out: vertical-accel setpoint (accel units)
  PidParams height_accel;     // in: vertical accel (accel units), out: collective (see collective_output_scale)
  double rate_hz = 250.0;     // Update rate, Hz, (0, 10000]; the rig calls Update at this rate, dt = 1/rate_hz
  // Feed-forward base power, 0..1: the power at which the four motors hold the weight.
  // The collective from the acceleration loop is added to it.
  double hover_power = 0.70710678118654752;
  double angle_scale = 1.0;   // angle-loop input units per rad (> 0); 180/pi for degrees
  double rate_scale = 1.0;    // rate-loop input units per rad/s (> 0)
  double height_scale = 1.0;  // height-loop input units per m (> 0)
  double speed_scale = 1.0;   // speed-loop input units per m/s (> 0)
  double accel_scale = 1.0;   // accel-loop input units per m/s^2 (> 0)
  // Added to the accel-loop output: this times the accel setpoint (accel-loop output per
  // accel input unit, >= 0). 0 = pure feedback (the paper).
  double height_accel_feedforward = 0.0;
  // additive mixer: motor power per rate-loop output unit; wrench mixer: N m per unit. > 0
  double attitude_output_scale = 1.0;
  // additive mixer: motor power per accel-loop output unit; wrench mixer: m/s^2 of
  // vertical acceleration per unit (thrust = hover thrust * (g + a) / g). > 0
  double collective_output_scale = 1.0;
  double max_tilt_rad = 0.6;      // roll and pitch commands are clamped to +-this, (0, pi/2)
  bool tilt_compensation = true;  // scale the collective by 1/cos(tilt) (tilt capped at 60 deg)
  MixerParams mixer;
};

// Throws std::invalid_argument naming the field.
void ValidateStabiliserParams(const StabiliserParams& p);

// Intermediate values of the last Update, for logs and tests.
struct StabiliserDebug {
  Eigen::Vector3d rate_setpoint = Eigen::Vector3d::Zero();  // rate-loop input units
  Eigen::Vector3d attitude_output = Eigen::Vector3d::Zero(); // rate-loop outputs (roll, pitch, yaw)
  double speed_setpoint = 0.0;  // speed units
  double accel_setpoint = 0.0;  // accel units
  double collective = 0.0;      // accel-loop output incl. feed-forward
  double base_power = 0.0;      // additive mode
  double thrust_n = 0.0;        // wrench mode
  double roll_pitch_scale = 1.0;
};

class Stabiliser {
 public:
  explicit Stabiliser(const StabiliserParams& params);

  // One control step. Uses only the estimate's q_WB, w_WB_B, p_WB.z (height), v_WB.z and
  // a_WB.z. The command's roll/pitch/yaw are ZYX Euler angles (rad), height_m in m;
  // max_thrust_ratio caps the collective at that fraction of the hover thrust, and,
  // below 1, scales the torques by it too; maybe_landed holds the attitude integrals.
  msgs::MotorCommand Update(const msgs::NavEstimate& est, const msgs::AttitudeHeightCommand& cmd,
                            msgs::TimeNs t);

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

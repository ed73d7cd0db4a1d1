#include "nav/control/stabiliser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "nav/control/attitude.h"

namespace boomerang::nav {
namespace {

constexpr double kGravity = 9.80665;  // m/s^2, the thrust model's reference
constexpr double kMinCosTilt = 0.5;   // tilt compensation stops growing past 60 deg
constexpr double kNoCap = std::numeric_limits<double>::infinity();

}  // namespace

Stabiliser::Stabiliser(const StabiliserParams& params)
    : params_((ValidateParams("stabiliser", params), params)),
      mixer_(params_.mixer),
      dt_(1.0 / params_.rate_hz),
      hover_thrust_n_(mixer_.UniformThrust(params_.hover_power)),
      roll_angle_(params_.roll_angle),
      roll_rate_(params_.roll_rate),
      pitch_angle_(params_.pitch_angle),
      pitch_rate_(params_.pitch_rate),
      yaw_angle_(params_.yaw_angle),
      yaw_rate_(params_.yaw_rate),
      height_position_(params_.height_position),
      height_speed_(params_.height_speed),
      height_accel_(params_.height_accel) {}

void Stabiliser::Reset() {
  for (Pid* pid : {&roll_angle_, &roll_rate_, &pitch_angle_, &pitch_rate_, &yaw_angle_, &yaw_rate_, &height_position_,
                   &height_speed_, &height_accel_}) {
    pid->Reset();
  }
  has_yaw_ = false;
  yaw_prev_ = yaw_continuous_ = 0.0;
  yaw_lambda_ = 0.0;
  debug_ = {};
}

msgs::MotorCommand Stabiliser::Update(const msgs::NavEstimate& est, const msgs::AttitudeHeightCommand& cmd,
                                      msgs::TimeNs t) {
  const StabiliserParams& p = params_;
  const double dt = dt_;
  const EulerTilt attitude = ToEulerZyxAndCosTilt(est.q_WB);
  const EulerZyx& att = attitude.euler;
  // On the ground the attitude errors are the ground's doing: integrating them would
  // leave a torque the ground answers and the motors keep fighting.
  for (Pid* pid : {&roll_angle_, &roll_rate_, &pitch_angle_, &pitch_rate_, &yaw_angle_, &yaw_rate_}) {
    pid->HoldIntegral(cmd.maybe_landed);
  }

  // Angle loops -> rate setpoints (rate-loop units).
  const double as = p.angle_scale;
  const double roll_sp = std::clamp(cmd.roll, -p.max_tilt_rad, p.max_tilt_rad);
  const double pitch_sp = std::clamp(cmd.pitch, -p.max_tilt_rad, p.max_tilt_rad);
  yaw_continuous_ = has_yaw_ ? yaw_continuous_ + WrapAngle(att.yaw - yaw_prev_) : att.yaw;
  yaw_prev_ = att.yaw;
  has_yaw_ = true;
  const double yaw_error = WrapAngle(cmd.yaw - att.yaw);
  Eigen::Vector3d rate_sp;
  rate_sp.x() = roll_angle_.Update(roll_sp * as, att.roll * as, dt);
  rate_sp.y() = pitch_angle_.Update(pitch_sp * as, att.pitch * as, dt);
  rate_sp.z() = yaw_angle_.Update((yaw_continuous_ + yaw_error) * as, yaw_continuous_ * as, dt);

  // Rate loops -> attitude commands.
  const double rs = p.rate_scale;
  Eigen::Vector3d u;
  u.x() = roll_rate_.Update(rate_sp.x(), est.w_WB_B.x() * rs, dt);
  u.y() = pitch_rate_.Update(rate_sp.y(), est.w_WB_B.y() * rs, dt);
  u.z() = yaw_rate_.Update(rate_sp.z(), est.w_WB_B.z() * rs, dt);

  // Height: position -> speed -> acceleration -> collective; or, in stabilized manual
  // flight, the pilot's collective (the height loops wait, cleared, for the next mode).
  const bool manual_collective = std::isfinite(cmd.collective_ratio);
  double speed_sp = 0.0, accel_sp = 0.0, collective = 0.0;
  if (manual_collective) {
    height_position_.Reset();
    height_speed_.Reset();
    height_accel_.Reset();
  } else {
    speed_sp = height_position_.Update(cmd.height_m * p.height_scale, est.p_WB.z() * p.height_scale, dt);
    accel_sp = height_speed_.Update(speed_sp, est.v_WB.z() * p.speed_scale, dt);
    collective =
        height_accel_.Update(accel_sp, est.a_WB.z() * p.accel_scale, dt) + p.height_accel_feedforward * accel_sp;
  }
  const double cos_tilt = std::max(attitude.cos_tilt, kMinCosTilt);

  msgs::MotorCommand out;
  out.t_sample = t;
  debug_.rate_setpoint = rate_sp;
  debug_.attitude_output = u;
  debug_.speed_setpoint = speed_sp;
  debug_.accel_setpoint = accel_sp;
  debug_.collective = collective;
  if (p.mixer.mode == MixerMode::kAdditive) {
    double base = p.hover_power + p.collective_output_scale * collective;
    // Thrust goes with power squared, so 1/cos of thrust is 1/sqrt(cos) of power.
    if (p.tilt_compensation) base /= std::sqrt(cos_tilt);
    if (manual_collective)
      base = p.hover_power * std::sqrt(std::max(cmd.collective_ratio, 0.0));  // as flown: no compensation
    // The cap scales the whole wrench: below the hover thrust the torques fall with it.
    // Thrust goes with power squared, torque with base times differential power, so
    // both the base and the differential scale by the root of the cap.
    double attitude_scale = p.attitude_output_scale;
    if (cmd.max_thrust_ratio < kNoCap) {
      const double root = std::sqrt(cmd.max_thrust_ratio);
      base = std::min(base, p.hover_power * root);
      attitude_scale *= std::min(1.0, root);
    }
    const Eigen::Vector3d s = attitude_scale * u;
    out.power = mixer_.MixAdditive(base, s.x(), s.y(), s.z());
    debug_.base_power = base;
    debug_.thrust_n = 0.0;
    debug_.roll_pitch_scale = 1.0;
  } else {
    const double a_z = p.collective_output_scale * collective;
    double thrust = std::max(hover_thrust_n_ * (kGravity + a_z) / kGravity, 0.0);
    if (p.tilt_compensation) thrust /= cos_tilt;
    if (manual_collective) thrust = std::max(cmd.collective_ratio, 0.0) * hover_thrust_n_;
    thrust = std::min(thrust, cmd.max_thrust_ratio * hover_thrust_n_);
    BodyWrench w;
    w.thrust_n = thrust;
    // The cap scales the whole wrench: below the hover thrust the torques fall with it,
    // or the mixer, which serves roll and pitch torque before the collective, would keep
    // two motors spinning against the ground.
    w.torque_B = (p.attitude_output_scale * std::min(1.0, cmd.max_thrust_ratio)) * u;
    const WrenchMix mix = mixer_.MixWrench(w, yaw_lambda_);
    yaw_lambda_ = mix.yaw_lambda;
    out.power = mix.power;
    debug_.base_power = 0.0;
    debug_.thrust_n = thrust;
    debug_.roll_pitch_scale = mix.roll_pitch_scale;
  }
  return out;
}

}  // namespace boomerang::nav

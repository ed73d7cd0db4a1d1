#include "nav/flight_controller/flight_controller.h"

#include <algorithm>
#include <cmath>

#include "nav/control/attitude.h"
#include "nav/control/mixer.h"

namespace boomerang::nav {
namespace {

// A command the FC can fly: finite angles and height, a cap that is a cap.
bool Flyable(const msgs::AttitudeHeightCommand& c) {
  return std::isfinite(c.roll) && std::isfinite(c.pitch) && std::isfinite(c.yaw) && std::isfinite(c.height_m) &&
         c.max_thrust_ratio >= 0.0;  // false for NaN; +inf is no cap
}

}  // namespace

FlightController::FlightController(const FlightControllerParams& params)
    : params_((ValidateParams("flight_controller", params), params)),
      ahrs_(params_.ahrs),
      height_(params_.height),
      failsafe_(params_.failsafe),
      stabiliser_(params_.stabiliser),
      manual_(params_.manual),
      motor_monitor_(params_.motors) {}

void FlightController::OnImu(const msgs::ImuSample& imu) {
  latest_t_ = std::max(latest_t_, imu.t_sample);
  ahrs_.OnImu(imu);
  if (!ahrs_.initialized()) return;
  height_.OnImu(imu, ahrs_.q_WB());
  estimate_.t_sample = imu.t_sample;
  estimate_.q_WB = ahrs_.q_WB();
  estimate_.w_WB_B = ahrs_.w_WB_B();
  estimate_.p_WB.z() = height_.height_m();
  estimate_.v_WB.z() = height_.vertical_speed_mps();
  estimate_.a_WB.z() = height_.vertical_accel_mps2();
}

void FlightController::OnBaro(const msgs::BaroSample& baro) {
  latest_t_ = std::max(latest_t_, baro.t_sample);
  height_.OnBaro(baro);
  estimate_.p_WB.z() = height_.height_m();
  estimate_.v_WB.z() = height_.vertical_speed_mps();
}

void FlightController::OnControl(const msgs::AttitudeHeightCommand& cmd) {
  if (!Flyable(cmd)) return;
  if (has_command_ && cmd.t_sample < command_.t_sample) return;  // overtaken on the link
  command_ = cmd;
  has_command_ = true;
}

void FlightController::OnNavStatus(const msgs::NavStatus& status) {
  latest_t_ = std::max(latest_t_, status.t_sample);
  companion_health_ = status.health;
  companion_state_ = status.state;
  const bool enabled = msgs::MotorsEnabledIn(status.state);
  if (enabled && !armed_) armed_t_ = status.t_sample;
  if (!enabled && armed_) failsafe_.Reset();
  armed_ = enabled;
}

void FlightController::Disarmed() {
  // Nothing may wind up while the motors are off.
  motors_.power.fill(0.0);
  stabiliser_.Reset();
  thrust_ratio_ = 0.0;
}

const msgs::MotorCommand& FlightController::RunStabiliser(msgs::TimeNs t) {
  motors_.t_sample = t;
  if (!armed_ || !ahrs_.initialized()) {
    flown_ = {};
    Disarmed();
    return motors_;
  }
  const bool pilot = msgs::IsManual(companion_state_) && rc_.link_ok &&
                     (rc_.mode == msgs::ManualMode::kStabilized || rc_.mode == msgs::ManualMode::kAltitude);
  if (pilot) {
    FlyPilot(t);
    motors_ = stabiliser_.Update(estimate_, flown_, t);
    Flown();
    return motors_;
  }
  manual_mode_ = msgs::ManualMode::kAuto;
  // Until the first command the timer runs from arming: a link dead from the start trips it.
  const msgs::TimeNs last_valid_t = has_command_ ? std::max(armed_t_, command_.t_sample) : armed_t_;
  // Keep the yaw the companion last asked for; with none, the one the vehicle has.
  const double yaw = has_command_ ? command_.yaw : YawZyx(ahrs_.q_WB());
  const CommandFailsafeOutput& fs =
      failsafe_.Update(t, last_valid_t, height_.height_m(), height_.vertical_speed_mps(), thrust_ratio_, yaw);
  if (fs.state == CommandFailsafeState::kLanded) {
    flown_ = fs.command;
    Disarmed();
    return motors_;
  }
  if (fs.state == CommandFailsafeState::kNominal) {
    // Armed, but no fresh command yet (the first is on its way): idle, as PX4 will not
    // enter offboard before the set points stream.
    const bool fresh = has_command_ && t - command_.t_sample <= msgs::FromSeconds(params_.failsafe.command_timeout_s);
    if (!fresh) {
      flown_ = {};
      Disarmed();
      return motors_;
    }
    flown_ = command_;
  } else {
    flown_ = fs.command;
  }
  motors_ = stabiliser_.Update(estimate_, flown_, t);
  Flown();
  return motors_;
}

void FlightController::Flown() {
  thrust_ratio_ = ThrustOverHover(motors_.power, params_.stabiliser.hover_power);
  const bool flying = thrust_ratio_ > 0.0 && height_.height_m() > params_.failsafe.touchdown_height_m;
  motor_monitor_.Observe(motors_, flying);
}

void FlightController::FlyPilot(msgs::TimeNs t) {
  if (rc_.mode != manual_mode_) {
    // A switch in flight starts the new mode's set points where the vehicle is.
    manual_.Reset(estimate_);
    manual_mode_ = rc_.mode;
  }
  flown_ = manual_.Update(rc_, estimate_, t, 1.0 / params_.stabiliser.rate_hz);
}

msgs::VehicleStatus FlightController::Status(msgs::TimeNs t) const {
  msgs::VehicleStatus s;
  s.t_sample = t;
  if (!armed_) {
    s.state = msgs::VehicleState::kDisarmed;
  } else if (failsafe_.state() == CommandFailsafeState::kLanded) {
    s.state = msgs::VehicleState::kLanded;
  } else if (thrust_ratio_ > 0.0 && height_.height_m() > params_.failsafe.touchdown_height_m) {
    s.state = msgs::VehicleState::kAirborne;
  } else {
    s.state = msgs::VehicleState::kArmed;
  }
  s.rc_link_ok = rc_.link_ok;
  s.return_home_switch = rc_.return_home_switch;
  s.command_failsafe = failsafe_.state() != CommandFailsafeState::kNominal;
  s.motor_failing = motor_monitor_.failing();
  s.failing_motor = motor_monitor_.failing_motor();
  s.thrust_ratio = thrust_ratio_;
  return s;
}

msgs::Vector3Stamped FlightController::Rotation(msgs::TimeNs t) const {
  const EulerZyx e = ToEulerZyx(ahrs_.q_WB());
  msgs::Vector3Stamped r;
  r.t_sample = t;
  r.value = Eigen::Vector3d(e.roll, e.pitch, e.yaw);
  return r;
}

}  // namespace boomerang::nav

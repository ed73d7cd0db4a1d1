#pragma once
// The stabiliser's nine PIDs, their units and the mixer (nav/control/stabiliser.h).
#include "nav/control/mixer_params.h"
#include "nav/control/pid_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct StabiliserParams {
  PidParams roll_angle;  // in: roll (angle units), out: roll-rate setpoint (rate units)
  PidParams roll_rate;   // in: roll rate (rate units), out: roll command (see attitude_output_scale)
  PidParams pitch_angle;
  PidParams pitch_rate;
  PidParams yaw_angle;  // the yaw error is wrapped to (-pi, pi] before scaling
  PidParams yaw_rate;
  PidParams height_position;  // in: height (height units), out: climb-speed setpoint (speed units)
  PidParams height_speed;     // in: climb speed (speed units), out: vertical-accel setpoint (accel units)
  PidParams height_accel;     // in: vertical accel (accel units), out: collective (see collective_output_scale)
  double rate_hz = 250.0;     // Update rate, Hz; the rig calls Update at this rate, dt = 1/rate_hz
  // Feed-forward base power, 0..1: the power at which the four motors hold the weight.
  // The collective from the acceleration loop is added to it.
  double hover_power = 0.70710678118654752;
  double angle_scale = 1.0;   // angle-loop input units per rad; 180/pi for degrees
  double rate_scale = 1.0;    // rate-loop input units per rad/s
  double height_scale = 1.0;  // height-loop input units per m
  double speed_scale = 1.0;   // speed-loop input units per m/s
  double accel_scale = 1.0;   // accel-loop input units per m/s^2
  // Added to the accel-loop output: this times the accel setpoint (accel-loop output per
  // accel input unit, >= 0). 0 = pure feedback (the paper).
  double height_accel_feedforward = 0.0;
  // additive mixer: motor power per rate-loop output unit; wrench mixer: N m per unit.
  double attitude_output_scale = 1.0;
  // additive mixer: motor power per accel-loop output unit; wrench mixer: m/s^2 of
  // vertical acceleration per unit (thrust = hover thrust * (g + a) / g).
  double collective_output_scale = 1.0;
  double max_tilt_rad = 0.6;      // roll and pitch commands are clamped to +-this (YAML: max_tilt_deg)
  bool tilt_compensation = true;  // scale the collective by 1/cos(tilt) (tilt capped at 60 deg)
  MixerParams mixer;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("roll_angle", roll_angle);
    a->Section("roll_rate", roll_rate);
    a->Section("pitch_angle", pitch_angle);
    a->Section("pitch_rate", pitch_rate);
    a->Section("yaw_angle", yaw_angle);
    a->Section("yaw_rate", yaw_rate);
    a->Section("height_position", height_position);
    a->Section("height_speed", height_speed);
    a->Section("height_accel", height_accel);
    a->Visit("rate_hz", rate_hz, "Hz", Range::Above(0, 10000));
    a->Derived("hover_power", hover_power, "", Range::Between(0, 1), "the airframe's hover power");
    a->Visit("angle_scale", angle_scale, "per rad", Range::Positive());
    a->Visit("rate_scale", rate_scale, "per rad/s", Range::Positive());
    a->Visit("height_scale", height_scale, "per m", Range::Positive());
    a->Visit("speed_scale", speed_scale, "per m/s", Range::Positive());
    a->Visit("accel_scale", accel_scale, "per m/s^2", Range::Positive());
    a->Visit("height_accel_feedforward", height_accel_feedforward, "", Range::NonNegative());
    a->Visit("attitude_output_scale", attitude_output_scale, "", Range::Positive());
    a->Visit("collective_output_scale", collective_output_scale, "", Range::Positive());
    a->Visit("max_tilt_deg", max_tilt_rad, "deg", Range::Between(1e-6, 89.999), kRadPerDeg);
    a->Visit("tilt_compensation", tilt_compensation);
    a->Enum("mixer", mixer.mode, kMixerModeNames);
    a->Inline(mixer, "mixer.");
  }
};

}  // namespace boomerang::nav

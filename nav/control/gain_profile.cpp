#include "nav/control/gain_profile.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace boomerang::nav {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kPaperRateHz = 50.0;  // Unity's default FixedUpdate step, 0.02 s

// A row of the paper's tables. Note the column order there: P, D, I.
PidParams PaperPid(double kp, double kd, double ki) {
  PidParams p;
  p.kp = kp;
  p.kd = kd;
  p.ki = ki;
  p.derivative_mode = DerivativeMode::kPerStep;
  p.integral_mode = IntegralMode::kPerStep;
  p.derivative_source = DerivativeSource::kError;
  return p;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGravity = 9.80665;

// Our own loops: SI units, per-second I and D, derivative on measurement (no setpoint kick).
PidParams SiPid(double kp, double ki, double kd, double out_limit = kInf, double integral_limit = kInf) {
  PidParams p;
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  p.output_min = -out_limit;
  p.output_max = out_limit;
  p.integral_limit = integral_limit;
  p.derivative_mode = DerivativeMode::kPerSecond;
  p.integral_mode = IntegralMode::kPerSecond;
  p.derivative_source = DerivativeSource::kMeasurement;
  return p;
}

}  // namespace

GainProfile PaperGains() {
  GainProfile g;
  g.name = "paper";
  StabiliserParams& s = g.stabiliser;
  // Table 1, verbatim. Its first "Pitch" pair is the roll pair.
  s.roll_rate = PaperPid(0.01, 10, 0.00000001);
  s.roll_angle = PaperPid(0.1, 0, 0);
  s.pitch_rate = PaperPid(0.01, 10, 0.00000001);
  s.pitch_angle = PaperPid(0.1, 0, 0);
  s.yaw_rate = PaperPid(0.1, 200, 0.0);
  s.yaw_angle = PaperPid(0.1, 0, 0);
  s.height_accel = PaperPid(0.01, 1, 0.00001);
  s.height_speed = PaperPid(0.3, 10, 0.000001);
  s.height_position = PaperPid(0.1, 10, 0.000000001);
  s.rate_hz = kPaperRateHz;
  s.hover_power = 0.70710678118654752;
  // The acceleration layer owns the base power ("the initial power of the drone is height
  // acceleration layer control"): its result is added to its output every step. No clamp
  // on the accumulator: a height-setpoint step makes the per-step D terms kick +,-,+ and
  // those only cancel if the accumulator keeps them all (the motors clamp the power).
  s.height_accel.incremental = true;
  s.collective_output_scale = 0.02;          // power per unit: one-step loop gain ~0.55 on our airframe
  s.angle_scale = kDegPerRad;                // Unity's eulerAngles: degrees
  s.rate_scale = kDegPerRad / kPaperRateHz;  // degrees per FixedUpdate step
  s.height_scale = 1.0;                      // Unity units are metres
  s.speed_scale = 1.0;                       // m/s
  s.accel_scale = 1.0;                       // m/s^2
  s.height_accel_feedforward = 0.0;
  s.attitude_output_scale = 0.01;  // power per unit ("percent"): one-step D-loop gain ~1.1 roll, ~0.8 yaw
  s.max_tilt_rad = 0.6;
  s.tilt_compensation = false;          // not in the paper
  s.mixer.mode = MixerMode::kAdditive;  // "added or subtracted to each motor"

  PtpAutopilotParams& a = g.autopilot;
  // Table 2, verbatim: "X" is east, "Z" is north.
  a.north_accel = PaperPid(0.01, 1, 0.00001);
  a.north_speed = PaperPid(0.3, 10, 0.000001);
  a.north_position = PaperPid(0.1, 10, 0.000000001);
  a.x_accel = PaperPid(0.01, 1, 0.00001);
  a.x_speed = PaperPid(0.3, 10, 0.000001);
  a.x_position = PaperPid(0.1, 10, 0.000000001);
  a.rate_hz = kPaperRateHz;
  a.max_speed_mps = 8.0;
  a.max_tilt_rad = 0.35;
  // As in the height cascade, the acceleration layer owns its output (the commanded
  // acceleration, 1 m/s^2 per unit), held inside the tilt limit.
  a.accel_output_scale = 1.0;
  for (PidParams* accel : {&a.north_accel, &a.x_accel}) {
    accel->incremental = true;
    accel->output_max = kGravity * std::tan(a.max_tilt_rad) / a.accel_output_scale;
    accel->output_min = -accel->output_max;
  }
  // The one reading we add: a first-order low-pass (10 Hz, tau ~0.8 step) on each PtP D term.
  // Unity fed these loops exact positions; our estimate jumps at every 10 Hz GNSS fix, and
  // the per-step D chain (position kd 10 x speed kd 10 x the accel layer's pass-through)
  // turns a 5 cm jump into a 5 m/s^2 one-step kick, which the attitude loops (almost no
  // static stiffness: 1e-5 power per degree) rectify into a tilt that walks the vehicle
  // tens of metres. With clean GNSS the unfiltered profile holds within 0.4 m (docs/control.md).
  for (PidParams* pid : {&a.north_position, &a.north_speed, &a.north_accel, &a.x_position, &a.x_speed, &a.x_accel}) {
    pid->derivative_lpf_hz = 10.0;
  }
  a.yaw_mode = PtpYawMode::kFixed;
  a.yaw_rad = 0.0;
  a.position_scale = 1.0;
  a.speed_scale = 1.0;
  a.accel_scale = 1.0;
  a.accel_feedforward = 0.0;
  return g;
}

GainProfile TunedGains() {
  GainProfile g;
  g.name = "tuned";
  StabiliserParams& s = g.stabiliser;
  // The filter's rate: each step sees a new estimate (at 500 Hz every second one saw the
  // same). 250 Hz is PX4's attitude-loop rate and ~45x the rate loop's crossover.
  s.rate_hz = 250.0;
  s.roll_angle = SiPid(6.0, 0.0, 0.0, 3.5);  // rad -> rad/s, capped at 200 deg/s
  s.pitch_angle = s.roll_angle;
  s.roll_rate = SiPid(0.35, 0.05, 0.002, 1.5, 0.3);  // rad/s -> N m
  s.roll_rate.derivative_lpf_hz = 40.0;
  s.pitch_rate = s.roll_rate;
  s.yaw_angle = SiPid(2.5, 0.0, 0.0, 1.5);
  s.yaw_rate = SiPid(0.15, 0.05, 0.0, 0.2, 0.05);
  s.height_position = SiPid(1.2, 0.0, 0.0, 3.0);    // m -> m/s, climb/sink capped at 3 m/s
  s.height_speed = SiPid(4.0, 1.0, 0.0, 6.0, 3.0);  // m/s -> m/s^2; the I term trims hover power
  // The estimated acceleration is noisy and lags the thrust: the acceleration layer is a
  // pure feed-forward of its setpoint (gains zero, kept so a YAML can add feedback).
  s.height_accel = SiPid(0.0, 0.0, 0.0, 6.0);
  s.height_accel_feedforward = 1.0;
  s.hover_power = 0.70710678118654752;
  s.attitude_output_scale = 1.0;    // rate loops output N m
  s.collective_output_scale = 1.0;  // accel loop outputs m/s^2
  s.max_tilt_rad = 0.6;
  s.tilt_compensation = true;
  s.mixer.mode = MixerMode::kWrench;

  PtpAutopilotParams& a = g.autopilot;
  a.rate_hz = 100.0;
  a.x_position = SiPid(0.6, 0.0, 0.0);          // m -> m/s (max_speed_mps caps it)
  a.x_speed = SiPid(2.0, 0.3, 0.0, kInf, 1.5);  // m/s -> m/s^2 (the tilt limit caps it); I: wind
  a.x_accel = SiPid(0.0, 0.0, 0.0);             // feed-forward only, as for height
  a.north_position = a.x_position;
  a.north_speed = a.x_speed;
  a.north_accel = a.x_accel;
  a.accel_feedforward = 1.0;
  a.accel_output_scale = 1.0;
  a.max_speed_mps = 8.0;
  a.max_tilt_rad = 0.35;
  return g;
}

GainProfile GainProfileByName(const std::string& name) {
  if (name == "paper") return PaperGains();
  if (name == "tuned") return TunedGains();
  throw std::invalid_argument("unknown gain profile '" + name + "' (expected paper or tuned)");
}

std::vector<std::string> GainProfileNames() { return {"paper", "tuned"}; }

}  // namespace boomerang::nav

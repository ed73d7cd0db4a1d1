#pragma once
// One PID loop with the discretisations the gain profiles need: the paper's gains were
// tuned in Unity's FixedUpdate with per-step sums and differences, our own gains are
// per-second. The mode is data, so one class runs both.
#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/control/pid_params.h"

namespace boomerang::nav {

class Pid {
 public:
  explicit Pid(const PidParams& params = {});

  // Error form: error = setpoint - measurement. The derivative acts on the error
  // whatever derivative_source says (there is no measurement to use).
  double Update(double error, double dt);
  // Setpoint/measurement form: honours derivative_source.
  double Update(double setpoint, double measurement, double dt);

  // Clears the integral, the previous sample, the derivative filter and the hold: the
  // first Update after a Reset has no derivative term.
  void Reset();

  // While held, Update leaves the integral as it is (conditional-integration anti-windup
  // for a caller that knows its output is being cut further down the chain).
  void HoldIntegral(bool hold) { hold_integral_ = hold; }
  // A new cap on the integral term (output units; +inf: none), from the next Update.
  void SetIntegralLimit(double limit);

  const PidParams& params() const { return params_; }
  // The terms of the last Update (before the output clamp), output units. In the
  // incremental form they are the step's increments.
  double p_term() const { return p_term_; }
  double i_term() const { return i_term_; }
  double d_term() const { return d_term_; }
  double output() const { return output_; }

 private:
  double Step(double error, double derivative_input, double dt);

  PidParams params_;
  // Derived from params_ once (the same expressions Step would evaluate every call).
  bool clamp_integral_ = false;  // ki != 0 and a finite integral_limit
  double integral_max_ = 0.0;    // integral_limit / |ki|: the bound on the accumulator
  double lpf_tau_s_ = 0.0;       // derivative filter time constant, s (0 = no filter)
  double lpf_dt_ = -1.0;         // the dt lpf_alpha_ belongs to
  double lpf_alpha_ = 0.0;       // dt / (dt + tau)
  double integral_ = 0.0;        // sum(e) or sum(e dt), per integral_mode
  double prev_x_ = 0.0;
  bool has_prev_ = false;
  bool hold_integral_ = false;
  double d_filtered_ = 0.0;
  double p_term_ = 0.0;
  double i_term_ = 0.0;
  double d_term_ = 0.0;
  double output_ = 0.0;
};

// Inline: the stabiliser runs nine of these 250 times a second; inlined, the compiler
// interleaves the independent loops instead of calling them one after the other.
inline double Pid::Update(double error, double dt) { return Step(error, error, dt); }

inline double Pid::Update(double setpoint, double measurement, double dt) {
  const double error = setpoint - measurement;
  const double x = params_.derivative_source == DerivativeSource::kMeasurement ? -measurement : error;
  return Step(error, x, dt);
}

inline double Pid::Step(double error, double x, double dt) {
  const PidParams& p = params_;
  p_term_ = p.kp * error;

  if (!hold_integral_) integral_ += p.integral_mode == IntegralMode::kPerStep ? error : error * dt;
  if (clamp_integral_) {
    // Hold the accumulator, not just the term, so the integral does not wind up behind the clamp.
    integral_ = std::clamp(integral_, -integral_max_, integral_max_);
  }
  i_term_ = p.ki * integral_;

  double d_raw = 0.0;
  if (has_prev_) {
    d_raw = x - prev_x_;
    if (p.derivative_mode == DerivativeMode::kPerSecond) d_raw /= dt;
    d_raw *= p.kd;
  }
  prev_x_ = x;
  if (p.derivative_lpf_hz > 0.0) {
    if (dt != lpf_dt_) {  // the callers step at a fixed rate: computed once
      lpf_alpha_ = dt / (dt + lpf_tau_s_);
      lpf_dt_ = dt;
    }
    d_filtered_ += lpf_alpha_ * (d_raw - d_filtered_);
    d_term_ = d_filtered_;
  } else {
    d_term_ = d_raw;
  }
  has_prev_ = true;

  const double sum = p_term_ + i_term_ + d_term_;
  output_ = std::clamp(p.incremental ? output_ + sum : sum, p.output_min, p.output_max);
  return output_;
}

}  // namespace boomerang::nav

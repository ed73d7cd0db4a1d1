#pragma once
// A PID loop's gains, clamps and discretisation (nav/control/pid.h runs it).
#include <limits>

namespace boomerang::nav {

// How the derivative term is formed from two consecutive samples x_k, x_{k-1}.
enum class DerivativeMode {
  kPerStep,    // D = kd * (x_k - x_{k-1})          (Unity style: no division by dt)
  kPerSecond,  // D = kd * (x_k - x_{k-1}) / dt
};

// How the integral term accumulates the error e_k.
enum class IntegralMode {
  kPerStep,    // I = ki * sum(e_k)
  kPerSecond,  // I = ki * sum(e_k * dt)
};

// What the derivative acts on.
enum class DerivativeSource {
  kError,        // x = error: a setpoint step kicks the D term
  kMeasurement,  // x = -measurement: no kick on setpoint steps (same sign as kError)
};

struct PidParams {
  double kp = 0.0;  // output units per input unit; any sign, usually >= 0
  double ki = 0.0;  // output per (input * step) or per (input * s), see integral_mode
  double kd = 0.0;  // output per (input / step) or per (input / s), see derivative_mode
  // Output clamp, output units; output_min <= output_max. Infinite = no clamp.
  double output_min = -std::numeric_limits<double>::infinity();
  double output_max = std::numeric_limits<double>::infinity();
  // Anti-windup: |ki * accumulated error| (the I term, output units) is held to this. >= 0.
  double integral_limit = std::numeric_limits<double>::infinity();
  DerivativeMode derivative_mode = DerivativeMode::kPerSecond;
  IntegralMode integral_mode = IntegralMode::kPerSecond;
  DerivativeSource derivative_source = DerivativeSource::kError;
  // First-order low-pass on the derivative term, cutoff in Hz; 0 = off. >= 0.
  double derivative_lpf_hz = 0.0;
  // Incremental (velocity) form: output_k = clamp(output_{k-1} + P + I + D), the loop
  // owns its output and nudges it each step. false = positional form, output = P + I + D.
  bool incremental = false;
};

}  // namespace boomerang::nav

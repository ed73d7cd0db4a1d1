#pragma once
// A PID loop's gains, clamps and discretisation (nav/control/pid.h runs it).
#include <limits>

#include "rig/base/params.h"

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

inline const EnumNames<DerivativeMode> kDerivativeModeNames = {{"per_step", DerivativeMode::kPerStep},
                                                               {"per_second", DerivativeMode::kPerSecond}};
inline const EnumNames<IntegralMode> kIntegralModeNames = {{"per_step", IntegralMode::kPerStep},
                                                           {"per_second", IntegralMode::kPerSecond}};
inline const EnumNames<DerivativeSource> kDerivativeSourceNames = {{"error", DerivativeSource::kError},
                                                                   {"measurement", DerivativeSource::kMeasurement}};

struct PidParams {
  static constexpr const char* kParamBlock = "PID block";
  double kp = 0.0;  // output units per input unit; any sign, usually >= 0
  double ki = 0.0;  // output per (input * step) or per (input * s), see integral_mode
  double kd = 0.0;  // output per (input / step) or per (input / s), see derivative_mode
  // Output clamp, output units. Infinite = no clamp.
  double output_min = -std::numeric_limits<double>::infinity();
  double output_max = std::numeric_limits<double>::infinity();
  // Anti-windup: |ki * accumulated error| (the I term, output units) is held to this.
  double integral_limit = std::numeric_limits<double>::infinity();
  DerivativeMode derivative_mode = DerivativeMode::kPerSecond;
  IntegralMode integral_mode = IntegralMode::kPerSecond;
  DerivativeSource derivative_source = DerivativeSource::kError;
  // First-order low-pass on the derivative term, cutoff in Hz; 0 = off.
  double derivative_lpf_hz = 0.0;
  // Incremental (velocity) form: output_k = clamp(output_{k-1} + P + I + D), the loop
  // owns its output and nudges it each step. false = positional form, output = P + I + D.
  bool incremental = false;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kp", kp, "", Range::Any());
    a->Visit("ki", ki, "", Range::Any());
    a->Visit("kd", kd, "", Range::Any());
    a->Visit("output_min", output_min, "", Range::Any().OrInfinite());
    a->Visit("output_max", output_max, "", Range::Any().OrInfinite());
    a->Check(output_min <= output_max, "output_min", "must not exceed output_max");
    a->Visit("integral_limit", integral_limit, "", Range::NonNegative().OrInfinite());
    a->Enum("derivative_mode", derivative_mode, kDerivativeModeNames);
    a->Enum("integral_mode", integral_mode, kIntegralModeNames);
    a->Enum("derivative_source", derivative_source, kDerivativeSourceNames);
    a->Visit("derivative_lpf_hz", derivative_lpf_hz, "Hz", Range::NonNegative());
    a->Visit("incremental", incremental);
  }
};

}  // namespace boomerang::nav

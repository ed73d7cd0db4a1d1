#include "nav/control/pid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace boomerang::nav {

void ValidatePidParams(const PidParams& p, const char* what) {
  auto fail = [&](const char* field) {
    throw std::invalid_argument(std::string(what) + "." + field + " is out of range");
  };
  if (!std::isfinite(p.kp)) fail("kp");
  if (!std::isfinite(p.ki)) fail("ki");
  if (!std::isfinite(p.kd)) fail("kd");
  if (std::isnan(p.output_min) || std::isnan(p.output_max) || p.output_min > p.output_max) fail("output_min");
  if (std::isnan(p.integral_limit) || p.integral_limit < 0.0) fail("integral_limit");
  if (!(p.derivative_lpf_hz >= 0.0)) fail("derivative_lpf_hz");
}

Pid::Pid(const PidParams& params) : params_(params) {
  ValidatePidParams(params_, "pid");
  const PidParams& p = params_;
  clamp_integral_ = p.ki != 0.0 && std::isfinite(p.integral_limit);
  if (clamp_integral_) integral_max_ = p.integral_limit / std::abs(p.ki);
  if (p.derivative_lpf_hz > 0.0) lpf_tau_s_ = 1.0 / (2.0 * std::numbers::pi * p.derivative_lpf_hz);
}

void Pid::Reset() {
  integral_ = 0.0;
  prev_x_ = 0.0;
  has_prev_ = false;
  hold_integral_ = false;
  d_filtered_ = 0.0;
  p_term_ = i_term_ = d_term_ = output_ = 0.0;
}

}  // namespace boomerang::nav

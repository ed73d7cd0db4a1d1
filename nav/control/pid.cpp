#include "nav/control/pid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace boomerang::nav {

Pid::Pid(const PidParams& params) : params_(params) {
  ValidateParams("pid", params_);
  const PidParams& p = params_;
  clamp_integral_ = p.ki != 0.0 && std::isfinite(p.integral_limit);
  if (clamp_integral_) integral_max_ = p.integral_limit / std::abs(p.ki);
  if (p.derivative_lpf_hz > 0.0) lpf_tau_s_ = 1.0 / (2.0 * std::numbers::pi * p.derivative_lpf_hz);
}

void Pid::SetIntegralLimit(double limit) {
  params_.integral_limit = limit;
  clamp_integral_ = params_.ki != 0.0 && std::isfinite(limit);
  integral_max_ = clamp_integral_ ? limit / std::abs(params_.ki) : 0.0;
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

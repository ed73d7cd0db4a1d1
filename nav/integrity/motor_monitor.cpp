#include "nav/integrity/motor_monitor.h"

#include <cmath>

namespace boomerang::nav {

MotorMonitor::MotorMonitor(const MotorMonitorParams& params)
    : params_((ValidateParams("nav.motors", params), params)) {}

void MotorMonitor::Observe(const msgs::MotorCommand& command, bool flying) {
  const msgs::TimeNs t = command.t_sample;
  if (!params_.enabled || !flying) {
    started_ = false;
    imbalanced_since_ = -1;
    imbalanced_motor_ = -1;
    last_t_ = t;
    return;  // a verdict, once given, stands: a motor does not heal in flight
  }
  const double dt = last_t_ < 0 ? 0.0 : msgs::ToSeconds(t - last_t_);
  last_t_ = t;
  const double k = started_ ? -std::expm1(-dt / params_.window_s) : 1.0;
  double total = 0.0;
  for (int i = 0; i < msgs::kMotorCount; ++i) {
    mean_[i] += k * (command.power[i] - mean_[i]);
    total += mean_[i];
  }
  started_ = true;
  // The motor working hardest against the mean of the others.
  int worst = 0;
  for (int i = 1; i < msgs::kMotorCount; ++i) {
    if (mean_[i] > mean_[worst]) worst = i;
  }
  const double others = (total - mean_[worst]) / (msgs::kMotorCount - 1);
  const bool imbalanced = others > 0.0 && mean_[worst] > (1.0 + params_.imbalance) * others;
  if (!imbalanced) {
    imbalanced_since_ = -1;
    imbalanced_motor_ = -1;
    return;
  }
  if (imbalanced_motor_ != worst) {
    imbalanced_motor_ = worst;
    imbalanced_since_ = t;
  }
  if (failing_motor_ < 0 && msgs::ToSeconds(t - imbalanced_since_) >= params_.after_s) failing_motor_ = worst;
}

}  // namespace boomerang::nav

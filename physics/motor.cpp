#include "physics/motor.h"

#include <cmath>

namespace boomerang::physics {

std::string_view TorqueModelName(TorqueModel model) { return NameOf(kTorqueModelNames, model); }

std::optional<TorqueModel> TorqueModelFromName(std::string_view name) { return ValueOf(kTorqueModelNames, name); }

Motor::Motor(const MotorParams& params) : params_(params), rpm_(params.idle_rpm) {}

double Motor::CommandedRpm(double power) const {
  // Written so that NaN falls to 0: a broken command must not spin the motor up.
  const double p = power > 0.0 ? (power < 1.0 ? power : 1.0) : 0.0;
  return params_.idle_rpm + (params_.max_rpm - params_.idle_rpm) * p;
}

void Motor::Step(double power, double dt_s) {
  const double target = CommandedRpm(power);
  if (params_.time_constant_s <= 0.0) {
    rpm_ = target;
    return;
  }
  if (dt_s != lag_dt_s_) {
    // -expm1 keeps full precision when dt << tau.
    lag_factor_ = -std::expm1(-dt_s / params_.time_constant_s);
    lag_dt_s_ = dt_s;
  }
  rpm_ += (target - rpm_) * lag_factor_;
}

double Motor::ReactionTorque() const {
  switch (params_.torque_model) {
    case TorqueModel::kLinear:
      return params_.torque_coefficient_nm_per_rpm * rpm_;
    case TorqueModel::kQuadratic:
      return params_.torque_coefficient_nm_per_rpm2 * rpm_ * rpm_;
  }
  return 0.0;
}

}  // namespace boomerang::physics

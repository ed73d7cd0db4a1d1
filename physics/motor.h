#pragma once
// One motor and its propeller, as the paper models them: rpm linear in motor power,
// thrust quadratic in rpm, reaction torque linear in rpm. Beyond the paper: an optional
// first-order lag on rpm and a quadratic torque model.
#include <optional>
#include <string_view>

#include "rig/base/params.h"

namespace boomerang::physics {

// How the propeller's drag torque (felt by the body as a reaction torque) grows with rpm.
enum class TorqueModel {
  kLinear,     // Q = kQ * rpm (the paper)
  kQuadratic,  // Q = kQ2 * rpm^2 (momentum / blade-element theory)
};

inline const EnumNames<TorqueModel> kTorqueModelNames = {{"linear", TorqueModel::kLinear},
                                                         {"quadratic", TorqueModel::kQuadratic}};
std::string_view TorqueModelName(TorqueModel model);  // "linear", "quadratic"
std::optional<TorqueModel> TorqueModelFromName(std::string_view name);

struct MotorParams {
  double max_rpm = 7460.0;                          // rpm at power 1; > idle_rpm
  double idle_rpm = 0.0;                            // rpm at power 0 (armed idle); [0, max_rpm)
  double time_constant_s = 0.025;                   // s, first-order lag of rpm behind its command; 0 = none; [0, 1]
  double thrust_coefficient_n_per_rpm2 = 1.216e-7;  // kT: thrust = kT * rpm^2; > 0
  TorqueModel torque_model = TorqueModel::kLinear;
  double torque_coefficient_nm_per_rpm = 9.97e-6;    // kQ for kLinear: Q = kQ * rpm; >= 0
  double torque_coefficient_nm_per_rpm2 = 1.891e-9;  // kQ2 for kQuadratic: Q = kQ2 * rpm^2; >= 0

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("max_rpm", max_rpm, "rpm", Range::Positive());
    a->Visit("idle_rpm", idle_rpm, "rpm", Range::NonNegative());
    a->Check(idle_rpm < max_rpm, "idle_rpm", "must be below max_rpm");
    a->Visit("time_constant_s", time_constant_s, "s", Range::Between(0, 1));
    a->Visit("thrust_coefficient_n_per_rpm2", thrust_coefficient_n_per_rpm2, "N/rpm^2", Range::Positive());
    a->Enum("torque_model", torque_model, kTorqueModelNames);
    a->Visit("torque_coefficient_nm_per_rpm", torque_coefficient_nm_per_rpm, "N m/rpm", Range::NonNegative());
    a->Visit("torque_coefficient_nm_per_rpm2", torque_coefficient_nm_per_rpm2, "N m/rpm^2", Range::NonNegative());
  }
};

class Motor {
 public:
  explicit Motor(const MotorParams& params);

  // The rpm a steady power (clamped to [0, 1]; NaN counts as 0) settles at.
  double CommandedRpm(double power) const;

  // Advances by dt_s with the power held over the step. The lag is integrated exactly
  // (rpm relaxes as 1 - exp(-t/tau)); the factor is recomputed only when dt_s changes.
  void Step(double power, double dt_s);

  double rpm() const { return rpm_; }
  // Thrust along the rotor axis, N: exactly kT * rpm^2.
  double Thrust() const { return params_.thrust_coefficient_n_per_rpm2 * rpm_ * rpm_; }
  // Magnitude of the reaction torque on the body, N m (>= 0). Its direction is opposite
  // to the propeller's spin; the airframe's spin directions give the sign.
  double ReactionTorque() const;

  const MotorParams& params() const { return params_; }

 private:
  MotorParams params_;
  double rpm_ = 0.0;
  double lag_dt_s_ = -1.0;   // dt the factor below was computed for
  double lag_factor_ = 1.0;  // 1 - exp(-dt / tau)
};

}  // namespace boomerang::physics

#pragma once
// Motor-failure detection from the commands alone (no ESC telemetry on the paper's
// drone): a motor that has lost thrust (a damaged propeller, a weak ESC) makes the
// stabiliser ask it for more than the others, steadily. ArduPilot's "thrust loss" and
// "motor imbalance" checks are the analogue; PX4 uses ESC current where it has it.
#include <array>

#include "nav/integrity/motor_monitor_params.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

class MotorMonitor {
 public:
  explicit MotorMonitor(const MotorMonitorParams& params);

  // Each stabiliser command; flying: in the air (the averages restart on the ground).
  void Observe(const msgs::MotorCommand& command, bool flying);
  bool failing() const { return failing_motor_ >= 0; }
  // The motor judged failing (airframe.h's order), -1 for none.
  int failing_motor() const { return failing_motor_; }

 private:
  MotorMonitorParams params_;
  std::array<double, msgs::kMotorCount> mean_{};
  bool started_ = false;
  msgs::TimeNs last_t_ = -1;
  msgs::TimeNs imbalanced_since_ = -1;
  int imbalanced_motor_ = -1;
  int failing_motor_ = -1;
};

}  // namespace boomerang::nav

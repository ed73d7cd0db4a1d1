#pragma once
// Everything the flight stack is configured with (nav/flight_stack.h): a params-only header,
// so a scenario can hold one without pulling in the nav stack.
#include "nav/control/gain_profile.h"
#include "nav/control/manual_control_params.h"
#include "nav/estimation/estimator_params.h"
#include "nav/integrity/motor_monitor_params.h"
#include "nav/integrity/nav_health_params.h"
#include "nav/mission/mission_params.h"
#include "nav/visual_navigation_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct FlightStackParams {
  EstimatorParams estimator;
  GainProfile gains = TunedGains();
  MissionParams mission;
  VisualNavigationParams vision;  // off unless the rig turns it on with the camera
  NavHealthParams health;         // the integrity monitor (`nav.health:`)
  MotorMonitorParams motors;      // motor-failure detection (`nav.motors:`)
  ManualControlParams manual;     // the pilot's modes (`control.manual:`)
  // The filter propagates at this rate on the mean of the IMU samples in between (PX4's
  // EKF2 does the same): covariance propagation at 1 kHz would cost more than the
  // physics. Must divide the IMU rate.
  double filter_rate_hz = 250.0;
  double imu_rate_hz = 1000.0;    // what the IMU delivers, Hz (the rig copies the sensor's)
  double arm_delay_s = 0.5;       // s after the estimator is initialised before the motors spin up
  double liftoff_height_m = 1.0;  // below this on take-off the horizontal loops are held reset, m

  // The YAML's `nav:` mapping. The estimator, the gains and the mission have sections of
  // their own (estimator:, control:, mission:), each with its own list.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("filter_rate_hz", filter_rate_hz, "Hz", Range::Positive());
    a->Derived("imu_rate_hz", imu_rate_hz, "Hz", Range::Positive(), "sensors.imu.rate_hz");
    a->Visit("arm_delay_s", arm_delay_s, "s", Range::NonNegative());
    a->Visit("liftoff_height_m", liftoff_height_m, "m", Range::NonNegative());
    a->Section("vision", vision);
    a->Section("health", health);
    a->Section("motors", motors);
  }
};

}  // namespace boomerang::nav

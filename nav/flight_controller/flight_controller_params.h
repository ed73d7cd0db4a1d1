#pragma once
// Everything the flight controller is configured with (nav/flight_controller/flight_controller.h):
// a params-only header, so a scenario can hold one without pulling in the node.
#include "nav/control/manual_control_params.h"
#include "nav/control/stabiliser_params.h"
#include "nav/flight_controller/ahrs_params.h"
#include "nav/flight_controller/command_failsafe_params.h"
#include "nav/flight_controller/height_filter_params.h"
#include "nav/integrity/motor_monitor_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct FlightControllerParams {
  AhrsParams ahrs;
  HeightFilterParams height;
  CommandFailsafeParams failsafe;
  // The nine PIDs and the mixer. The rig copies the gain profile's (GainProfile::stabiliser,
  // the `control:` section) in, so this is no key of this section; the Stabiliser checks
  // it when the node is built.
  StabiliserParams stabiliser;
  // The stabilized and altitude modes: the scenario's `control.manual:` (the same
  // sticks as the companion's position mode), copied in by the rig; no key here.
  ManualControlParams manual;
  // The motor monitor on the FC's own stabiliser commands: the scenario's `nav.motors:`,
  // copied in by the rig (one monitor configuration); no key here.
  MotorMonitorParams motors;

  // The YAML's `flight_controller:` mapping.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("ahrs", ahrs);
    a->Section("height", height);
    a->Section("failsafe", failsafe);
  }
};

}  // namespace boomerang::nav

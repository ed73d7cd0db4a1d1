#pragma once
// The paper's two computers on the bus (docs/timing.md), for the pc and jetson_tx2
// timing profiles:
//   flight controller (the vehicle, Table 3's "Drone" column): IMU, barometer,
//     magnetometer, GPS receiver and RC receiver are wired to it; it keeps its own
//     attitude and height and flies the companion's /drone/control (nav::FlightController)
//   companion (Table 3's "ROS" column): the camera on CSI, an IMU of its own, the
//     vision, the map, the ESKF, the mission and the autopilot (nav::FlightStack)
//   the serial link between them (rosserial on a UART or USB CDC): the barometer,
//     magnetometer, GPS fix (/drone/position), /drone/rotation and /drone/status/drone go
//     down to the companion, and /drone/rc once a pilot flies (the position mode and the
//     mission need the sticks and the mode switch); /drone/control and
//     /drone/status/ros go up to the FC.
// Every crossing message is a row of timing.csv; so is every camera frame.
#include <cstdint>
#include <memory>

#include "nav/flight_controller/flight_controller.h"
#include "nav/flight_stack.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/image.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/status.h"
#include "rig/companion/compute_model.h"
#include "rig/companion/frame_pipeline.h"
#include "rig/faults/fault_injector.h"
#include "rig/link/link_budget.h"
#include "rig/link/linked_topic.h"
#include "rig/link/serial_link.h"
#include "rig/rate.h"
#include "rig/scenario.h"
#include "rig/timing_log.h"

namespace boomerang::rig {

// The topics that cross the link in a scenario, with their rates and sizes: what
// TwoComputers sends, for the link budget (`boomerang link-budget`, timing.md).
// `with_imu`: add the 1 kHz IMU that does not cross, to show why. /drone/rc is among them
// when the scenario has a pilot.
std::vector<link::LinkBudgetEntry> CrossingTopics(const Scenario& s, bool with_imu = false);

class TwoComputers {
 public:
  // `companion`: the nav stack that runs on the companion (its stabiliser unused).
  TwoComputers(const Scenario& s, std::uint64_t seed, nav::FlightStack& companion, TimingLog& log);

  // Sensor messages where they are wired, in the trial's topic order.
  void OnFcImu(const msgs::ImuSample& m) { fc_.OnImu(m); }
  void OnCompanionImu(const msgs::ImuSample& m) { companion_.OnImu(m); }
  void OnMag(const msgs::MagSample& m, msgs::TimeNs t);
  void OnBaro(const msgs::BaroSample& m, msgs::TimeNs t);
  void OnGps(const msgs::GpsFix& m, msgs::TimeNs t);
  // The receiver's frame, to the FC. From the first frame whose mode switch is off auto
  // (a pilot flies) the FC forwards its newest at timing.rc_forward_rate_hz; without a
  // pilot nothing of the sticks crosses.
  void OnRc(const msgs::RcFrame& m);
  // A camera frame in the companion's memory (after the camera's latency).
  void OnFrame(const msgs::Image& frame, msgs::TimeNs t) { pipeline_.OnArrival(frame, t); }

  // The flight controller's tick after its sensors: what came up the link, its
  // telemetry down, its stabiliser when due (the motor command, or null).
  const msgs::MotorCommand* StepFlightController(std::int64_t tick, msgs::TimeNs t);
  // The companion's tick after its IMU: what came down the link, the vision's frame that
  // finished (its report, or null), the autopilot and its status when due.
  const msgs::VisionFrameReport* StepCompanion(std::int64_t tick, msgs::TimeNs t);

  // The scenario's link faults act on every message sent from now (null: none).
  void SetFaults(FaultInjector* faults) { faults_ = faults; }
  // Messages a link fault took (off, intermittent), both directions.
  std::int64_t fault_dropped() const { return fault_dropped_; }

  const nav::FlightController& flight_controller() const { return fc_; }
  const link::SerialLink& downlink() const { return down_; }
  const link::SerialLink& uplink() const { return up_; }
  // The FC's attitude as the companion last heard it (/drone/rotation), rad.
  const msgs::Vector3Stamped& fc_rotation() const { return fc_rotation_; }

 private:
  template <class Msg>
  void Send(link::LinkedTopic<Msg>& topic, const Msg& m, msgs::TimeNs t, link::SerialLink& wire);

  nav::FlightStack& companion_;
  TimingLog& log_;
  FaultInjector* faults_ = nullptr;
  std::int64_t fault_dropped_ = 0;
  nav::FlightController fc_;
  link::SerialLink down_;  // FC -> companion
  link::SerialLink up_;    // companion -> FC
  link::LinkedTopic<msgs::BaroSample> baro_;
  link::LinkedTopic<msgs::MagSample> mag_;
  link::LinkedTopic<msgs::GpsFix> position_;
  link::LinkedTopic<msgs::Vector3Stamped> rotation_;
  link::LinkedTopic<msgs::VehicleStatus> vehicle_status_;
  link::LinkedTopic<msgs::AttitudeHeightCommand> control_;
  link::LinkedTopic<msgs::NavStatus> nav_status_;
  link::LinkedTopic<msgs::RcFrame> rc_;
  bool pilot_seen_ = false;
  ComputeModel compute_;
  FramePipeline pipeline_;
  TaskRate stabiliser_rate_, autopilot_rate_, status_rate_, rotation_rate_, rc_forward_rate_;
  msgs::Vector3Stamped fc_rotation_;
};

}  // namespace boomerang::rig

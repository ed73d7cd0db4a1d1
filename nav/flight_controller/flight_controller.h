#pragma once
// The flight controller node: the paper's Arduino Micro (16 MHz AVR). It is wired to the
// IMU (1 kHz), the barometer (50 Hz), the magnetometer (100 Hz), the GPS receiver and the
// RC receiver; the GPS is only forwarded to the companion by the rig, the FC never uses
// it. From its own sensors it keeps its own attitude (MahonyAhrs) and height
// (HeightFilter), as a small microcontroller would, and flies the companion's
// /drone/control with the nine PIDs and the mixer (Stabiliser). It arms on the companion's
// /drone/status/ros (MotorsEnabledIn), reports /drone/status/drone and /drone/rotation,
// and when the commands stop it takes over (CommandFailsafe): level, hold, descend, land.
//
// The pilot (docs/pilot.md): while the companion's mission is in a manual mode and the
// RC link is up, an RC mode switch on stabilized or altitude is flown here, from the
// sticks on the FC's own estimate (ManualControl), with no link in the loop; position
// needs the companion's estimate, so the FC flies the companion's command then, as in
// the automatic modes. The command-loss failsafe waits while the pilot flies.
//
// It never sees the companion's estimate: only commands and the mission mode cross the
// link. Like FlightStack it flies what it is given; the companion's mission holds the
// vehicle level and its autopilot reset on the ground, the failsafe does so for its own
// descent.
#include "nav/control/manual_control.h"
#include "nav/control/stabiliser.h"
#include "nav/flight_controller/ahrs.h"
#include "nav/flight_controller/command_failsafe.h"
#include "nav/flight_controller/flight_controller_params.h"
#include "nav/flight_controller/height_filter.h"
#include "nav/integrity/motor_monitor.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/status.h"

namespace boomerang::nav {

class FlightController {
 public:
  // Throws ParamError for params out of range.
  explicit FlightController(const FlightControllerParams& params);

  // At the IMU rate (1 kHz): the AHRS step and the height filter's prediction.
  void OnImu(const msgs::ImuSample& imu);
  void OnMag(const msgs::MagSample& mag) { ahrs_.OnMag(mag); }
  void OnBaro(const msgs::BaroSample& baro);
  void OnRc(const msgs::RcFrame& rc) { rc_ = rc; }
  // The newest RC frame (what the FC forwards to the companion once a pilot flies).
  const msgs::RcFrame& rc() const { return rc_; }
  // /drone/control from the companion, in arrival order. Valid: finite angles and height,
  // a thrust cap >= 0 (or +inf), sampled no earlier than the last valid one; an invalid
  // one is dropped, and does not feed the failsafe's timer.
  void OnControl(const msgs::AttitudeHeightCommand& cmd);
  // /drone/status/ros: armed while MotorsEnabledIn(state). Arming starts the failsafe's
  // timer (a link dead from the start also trips it); disarming resets the failsafe.
  void OnNavStatus(const msgs::NavStatus& status);
  // The companion's own judgement of its estimate, as its last status said.
  msgs::NavHealthState companion_health() const { return companion_health_; }

  // At the stabiliser's rate (params.stabiliser.rate_hz). Zero power, and the stabiliser
  // reset, while disarmed, before the AHRS has levelled and once the failsafe has landed.
  const msgs::MotorCommand& RunStabiliser(msgs::TimeNs t);

  // /drone/status/drone: the state, the RC link and switch, whether the failsafe flies,
  // and the collective thrust over the hover thrust of the last motor command.
  msgs::VehicleStatus Status(msgs::TimeNs t) const;
  // /drone/rotation: roll, pitch, yaw (ZYX, rad) of the AHRS.
  msgs::Vector3Stamped Rotation(msgs::TimeNs t) const;

  // What the stabiliser flies on: q_WB, w_WB_B, p_WB.z (height), v_WB.z, a_WB.z.
  const msgs::NavEstimate& estimate() const { return estimate_; }
  // The command flown at the last RunStabiliser (the companion's, or the failsafe's).
  const msgs::AttitudeHeightCommand& flown_command() const { return flown_; }
  CommandFailsafeState failsafe_state() const { return failsafe_.state(); }
  // The pilot flew the last RunStabiliser's command (stabilized or altitude, on the FC).
  bool pilot_flies() const { return manual_mode_ != msgs::ManualMode::kAuto; }
  bool armed() const { return armed_; }
  const MotorMonitor& motor_monitor() const { return motor_monitor_; }
  double thrust_ratio() const { return thrust_ratio_; }

  const MahonyAhrs& ahrs() const { return ahrs_; }
  const HeightFilter& height_filter() const { return height_; }
  const Stabiliser& stabiliser() const { return stabiliser_; }
  const FlightControllerParams& params() const { return params_; }

 private:
  void Disarmed();
  // The command just computed: its thrust ratio, and the motor monitor's step.
  void Flown();
  // Stabilized or altitude, on the FC's own estimate: the pilot's sticks to flown_.
  void FlyPilot(msgs::TimeNs t);

  FlightControllerParams params_;
  MahonyAhrs ahrs_;
  HeightFilter height_;
  CommandFailsafe failsafe_;
  Stabiliser stabiliser_;
  ManualControl manual_;
  MotorMonitor motor_monitor_;                              // on the stabiliser's commands, in the air
  msgs::ManualMode manual_mode_ = msgs::ManualMode::kAuto;  // the mode the pilot flew last; kAuto: none
  msgs::NavState companion_state_ = msgs::NavState::kIdle;
  msgs::NavEstimate estimate_;
  msgs::AttitudeHeightCommand command_;  // the newest valid one
  msgs::AttitudeHeightCommand flown_;
  msgs::MotorCommand motors_;
  msgs::RcFrame rc_;
  bool has_command_ = false;
  bool armed_ = false;
  msgs::NavHealthState companion_health_ = msgs::NavHealthState::kHealthy;
  msgs::TimeNs armed_t_ = 0;
  msgs::TimeNs latest_t_ = 0;  // the newest sensor or status stamp: the FC's clock
  double thrust_ratio_ = 0.0;
};

}  // namespace boomerang::nav

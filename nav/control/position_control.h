#pragma once
// The position mode (PX4's Position): the pilot's sticks to a horizontal speed on the
// nav's estimate, flown by the point-to-point autopilot's speed and acceleration loops.
// It runs where the estimate runs (the companion) and hands the flight controller an
// attitude and height command, as a PX4 offboard set point does.
//
//   roll, pitch sticks: a speed in the heading frame (pitch forward, roll right),
//                       max_speed_mps at full deflection;
//   released:           brake to below hold_speed_mps, then hold the position the
//                       estimate had then (the speed loops keep their wind trim);
//   yaw, throttle:      as the altitude mode (nav/control/manual_control.h): a yaw rate,
//                       a climb rate, the height held in the throttle's centre band.
#include "nav/control/manual_control.h"
#include "nav/control/manual_control_params.h"
#include "nav/control/ptp_autopilot.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/sensors.h"

namespace boomerang::nav {

class PositionControl {
 public:
  // `autopilot`: the loops it flies with (rate_hz, gains, tilt and speed caps). Throws
  // ParamError for params out of range.
  PositionControl(const ManualControlParams& manual, const PtpAutopilotParams& autopilot);

  // Entering the mode: the yaw and height set points from the estimate, the loops afresh.
  void Reset(const msgs::NavEstimate& est);
  // One autopilot step (1 / autopilot.rate_hz).
  msgs::AttitudeHeightCommand Update(const msgs::RcFrame& rc, const msgs::NavEstimate& est, msgs::TimeNs t);

  // Holding a position (the sticks released and the vehicle braked).
  bool holding() const { return holding_; }
  const Eigen::Vector3d& hold_point() const { return autopilot_.destination(); }

 private:
  ManualControlParams params_;
  ManualControl attitude_;  // yaw and height, in the altitude mode's way
  PtpAutopilot autopilot_;
  bool holding_ = false;
};

}  // namespace boomerang::nav

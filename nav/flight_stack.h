#pragma once
// Everything that runs on the drone, wired together: the estimator, the mission, the
// point-to-point autopilot and the stabiliser. It is fed sensor messages (in delivery
// order) and asked for motor commands at the control rates; it never sees truth.
#include <memory>
#include <string>
#include <vector>

#include "nav/control/manual_control.h"
#include "nav/control/position_control.h"
#include "nav/control/ptp_autopilot.h"
#include "nav/control/stabiliser.h"
#include "nav/estimation/estimator.h"
#include "nav/flight_stack_params.h"
#include "nav/integrity/motor_monitor.h"
#include "nav/integrity/nav_health.h"
#include "nav/mission/headway_guard.h"
#include "nav/mission/lost_position_guard.h"
#include "nav/mission/mission.h"
#include "nav/visual_navigation.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/image.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/status.h"

namespace boomerang::nav {

class FlightStack {
 public:
  explicit FlightStack(const FlightStackParams& params);

  void OnImu(const msgs::ImuSample& imu);
  void OnMag(const msgs::MagSample& mag) {
    health_.OnMag(mag);
    estimator_.OnMag(mag);
  }
  void OnBaro(const msgs::BaroSample& baro) {
    health_.OnBaro(baro);
    estimator_.OnBaro(baro);
  }
  void OnGps(const msgs::GpsFix& fix);
  // /drone/rc: the pilot's sticks and switches (in one stack straight from the receiver;
  // on a companion forwarded by the flight controller once a pilot flies).
  void OnRc(const msgs::RcFrame& rc) {
    rc_ = rc;
    rc_link_ = rc.link_ok;
    return_switch_ = rc.return_home_switch;
  }
  // /drone/camera/1: mapping while the GPS is good, map fixes and odometry once it is not.
  // Returns what the vision made of the frame; null when params.vision.enabled is false.
  const msgs::VisionFrameReport* OnImage(const msgs::Image& image);
  // The two halves of OnImage for a companion whose thinking takes time
  // (VisualNavigation::Process and Apply): StartFrame's report says what work the frame
  // took, FinishFrame's what came of it. No frame may start before the last one finished.
  const msgs::VisionFrameReport* StartFrame(const msgs::Image& image);
  const msgs::VisionFrameReport* FinishFrame();
  std::int64_t frames_seen() const { return frames_seen_; }

  // On a companion computer: what the flight controller says of itself
  // (/drone/status/drone): the RC link its receiver hears, and the thrust it flies with,
  // which the mission's touchdown test needs (in one stack it reads the motors).
  void OnVehicleStatus(const msgs::VehicleStatus& status);

  // The mission and the point-to-point autopilot; call at gains.autopilot.rate_hz.
  void RunAutopilot(msgs::TimeNs t);
  // The stabiliser; call at gains.stabiliser.rate_hz. Zero power while disarmed.
  const msgs::MotorCommand& RunStabiliser(msgs::TimeNs t);

  // /drone/nav/estimate, /drone/control and /drone/status/ros as they stand.
  const msgs::NavEstimate& estimate() const { return estimate_; }
  const msgs::AttitudeHeightCommand& control() const { return control_; }
  msgs::NavState state() const { return mission_.state(); }
  // The integrity monitor's judgement of the estimate (nav/integrity/nav_health.h).
  const msgs::NavHealth& health() const { return health_.status(); }
  msgs::NavStatus Status(msgs::TimeNs t) const { return {t, mission_.state(), health_.status().state}; }

  // What the nav reports about itself (rig/base/msgs/nav_report.h): its telemetry now,
  // and at the end of a flight its account of it. The rig records and judges these;
  // it never reaches into the components.
  msgs::NavTelemetry Telemetry() const;
  msgs::NavReport Report() const;

  // The ground map: one from an earlier flight to start with (throws MapFileError for a
  // bad file, BadInput when the camera is off and there is no map to load into), and
  // the current one saved (GridMap's file format).
  void LoadMap(const std::string& path);
  void SaveMap(const std::string& path) const;

  const FlightStackParams& params() const { return params_; }

 private:
  msgs::NavFrameOrigin FrameOrigin() const;
  // The wind-beyond-authority failsafe, after the mission's step and before the autopilot's.
  void GuardHeadway(msgs::TimeNs t);
  // The integrity monitor's step; its changes of state are notes in the mission's events.
  void JudgeHealth(msgs::TimeNs t);
  // The motor failing, by this stack's monitor (one stack) or the flight controller's
  // (two computers: /drone/status/drone); -1 for none.
  int FailingMotor() const { return motor_monitor_.failing() ? motor_monitor_.failing_motor() : fc_failing_motor_; }
  // The pilot flies (a manual mission state): the sticks to control_, in the mode the
  // mission is in (stabilized and altitude here as on the flight controller, position on
  // the estimate).
  void FlyManual(msgs::NavState mode, msgs::TimeNs t);
  // The sensor and motor failsafes on the monitor's checks: exclude a failing
  // magnetometer or barometer, land in place without the IMU or the barometer, or with a
  // motor failing.
  void GuardFaults(msgs::TimeNs t);
  // Over home with no fix to confirm it: wait (mission.lost.reacquire_s) for one before
  // the descent; failing that, the landing is one in place on an unsupported estimate.
  void GuardHomeLanding(msgs::TimeNs t);
  std::int64_t fixes_gated_seen_ = 0;

  FlightStackParams params_;
  Estimator estimator_;
  Mission mission_;
  HeadwayGuard headway_;
  NavHealthMonitor health_;
  MotorMonitor motor_monitor_;
  LostPositionGuard lost_;
  PtpAutopilot autopilot_;
  ManualControl manual_;
  PositionControl position_;
  Stabiliser stabiliser_;
  std::unique_ptr<VisualNavigation> vision_;
  msgs::NavEstimate estimate_;
  msgs::AttitudeHeightCommand control_;
  msgs::MotorCommand motors_;
  int imu_per_filter_step_ = 1;
  int imu_accumulated_ = 0;
  msgs::ImuSample imu_sum_;
  std::int64_t frames_seen_ = 0;
  bool gps_fix_ = false;
  bool rc_link_ = false;
  bool return_switch_ = false;
  msgs::RcFrame rc_;                                    // the last frame the receiver heard
  msgs::NavState manual_mode_ = msgs::NavState::kIdle;  // the manual mode flown last (kIdle: none)
  bool thrust_from_status_ = false;                     // a flight controller reports the thrust (two computers)
  int fc_failing_motor_ = -1;                           // the motor the flight controller's monitor says fails, -1 none
  double status_thrust_ratio_ = 0.0;
  msgs::TimeNs last_status_t_ = -1;  // the flight controller's last status (two computers)
  msgs::TimeNs initialized_at_ = -1;
  bool flying_ = false;                       // in the air, as JudgeHealth last judged it
  msgs::TimeNs critical_failing_since_ = -1;  // a critical sensor's check failing since
  bool mag_excluded_ = false, baro_excluded_ = false;
  bool fault_landing_ = false;         // the sensor or motor failsafe has decided
  msgs::TimeNs home_wait_since_ = -1;  // over home, waiting for a fix since
  msgs::TimeNs last_autopilot_t_ = -1;
};

}  // namespace boomerang::nav

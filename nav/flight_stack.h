#pragma once
// Everything that runs on the drone, wired together: the estimator, the mission, the
// point-to-point autopilot and the stabiliser. It is fed sensor messages (in delivery
// order) and asked for motor commands at the control rates; it never sees truth.
#include <memory>
#include <vector>

#include "nav/control/gain_profile.h"
#include "nav/control/ptp_autopilot.h"
#include "nav/control/stabiliser.h"
#include "nav/estimation/estimator.h"
#include "nav/mission/mission.h"
#include "nav/visual_navigation.h"
#include "rig/msgs/control.h"
#include "rig/msgs/estimate.h"
#include "rig/msgs/image.h"
#include "rig/msgs/sensors.h"
#include "rig/msgs/status.h"

namespace boomerang::nav {

struct FlightStackParams {
  EstimatorParams estimator;
  GainProfile gains = TunedGains();
  MissionParams mission;
  VisualNavigationParams vision;  // off unless the rig turns it on with the camera
  // The filter propagates at this rate on the mean of the IMU samples in between (PX4's
  // EKF2 does the same): covariance propagation at 1 kHz would cost more than the
  // physics. Must divide the IMU rate. (0, imu rate]
  double filter_rate_hz = 250.0;
  double imu_rate_hz = 1000.0;  // what the IMU delivers, Hz (the rig copies the sensor's)
  double arm_delay_s = 0.5;     // s after the estimator is initialised before the motors spin up
  double liftoff_height_m = 1.0;  // below this on take-off the horizontal loops are held reset, m
};

class FlightStack {
 public:
  explicit FlightStack(const FlightStackParams& params);

  void OnImu(const msgs::ImuSample& imu);
  void OnMag(const msgs::MagSample& mag) { estimator_.OnMag(mag); }
  void OnBaro(const msgs::BaroSample& baro) { estimator_.OnBaro(baro); }
  void OnGps(const msgs::GpsFix& fix);
  void OnRc(const msgs::RcFrame& rc) { rc_link_ = rc.link_ok; }
  // /drone/camera/1: mapping while the GPS is good, map fixes and odometry once it is not.
  void OnImage(const msgs::Image& image);
  std::int64_t frames_seen() const { return frames_seen_; }
  // The camera's part; null when params.vision.enabled is false.
  const VisualNavigation* vision() const { return vision_.get(); }
  VisualNavigation* vision() { return vision_.get(); }

  // The mission and the point-to-point autopilot; call at gains.autopilot.rate_hz.
  void RunAutopilot(msgs::TimeNs t);
  // The stabiliser; call at gains.stabiliser.rate_hz. Zero power while disarmed.
  const msgs::MotorCommand& RunStabiliser(msgs::TimeNs t);

  const msgs::NavEstimate& estimate() const { return estimate_; }
  const msgs::AttitudeHeightCommand& control() const { return control_; }
  const Mission& mission() const { return mission_; }
  const Estimator& estimator() const { return estimator_; }
  msgs::NavState state() const { return mission_.state(); }
  bool gps_fix() const { return gps_fix_; }
  // A fix the nav believes (not caught spoofing).
  bool gps_usable() const { return gps_fix_ && estimator_.gps_trusted(); }
  const FlightStackParams& params() const { return params_; }

 private:
  FlightStackParams params_;
  Estimator estimator_;
  Mission mission_;
  PtpAutopilot autopilot_;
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
  msgs::TimeNs initialized_at_ = -1;
  msgs::TimeNs last_autopilot_t_ = -1;
};

}  // namespace boomerang::nav

#include "nav/flight_stack.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nav/control/mixer.h"
#include "rig/base/bad_input.h"

namespace boomerang::nav {

FlightStack::FlightStack(const FlightStackParams& params)
    : params_((ValidateParams("nav", params), params)),
      estimator_(params.estimator),
      mission_(params.mission),
      headway_(params.mission.headway, params.gains.autopilot.max_tilt_rad),
      health_(params.health),
      motor_monitor_(params.motors),
      lost_(params.mission.lost),
      autopilot_(params.gains.autopilot),
      manual_(params.manual),
      position_(params.manual, params.gains.autopilot),
      stabiliser_(params.gains.stabiliser) {
  const double ratio = params.imu_rate_hz / params.filter_rate_hz;
  imu_per_filter_step_ = static_cast<int>(std::lround(ratio));
  if (imu_per_filter_step_ < 1 || std::abs(ratio - imu_per_filter_step_) > 1e-9) {
    throw ParamError("nav.filter_rate_hz = " + Range::Text(params.filter_rate_hz) + ": must divide the IMU rate (" +
                     Range::Text(params.imu_rate_hz) + " Hz)");
  }
  if (params.mission.headway.max_tilt_rad > params.gains.stabiliser.max_tilt_rad) {
    throw ParamError("mission.headway.max_tilt_deg = " + Range::Text(params.mission.headway.max_tilt_rad / kRadPerDeg) +
                     ": must not exceed the stabiliser's clamp, control.stabiliser.max_tilt_deg = " +
                     Range::Text(params.gains.stabiliser.max_tilt_rad / kRadPerDeg));
  }
  if (params.vision.enabled) vision_ = std::make_unique<VisualNavigation>(params.vision);
}

const msgs::VisionFrameReport* FlightStack::OnImage(const msgs::Image& image) {
  StartFrame(image);
  return FinishFrame();
}

const msgs::VisionFrameReport* FlightStack::StartFrame(const msgs::Image& image) {
  ++frames_seen_;
  if (!vision_) return nullptr;
  vision_->Process(image, estimator_, gps_fix_);
  return &vision_->last_frame();
}

const msgs::VisionFrameReport* FlightStack::FinishFrame() {
  if (!vision_) return nullptr;
  vision_->Apply(estimator_);
  const msgs::VisionFrameReport& frame = vision_->last_frame();
  health_.OnFrame(frame, estimate_.p_WB.z());
  if (vision_->fixes_gated() != fixes_gated_seen_) {
    fixes_gated_seen_ = vision_->fixes_gated();
    health_.OnMapFixNis(vision_->last_fix_nis());
  }
  if (estimator_.initialized()) {
    const Eigen::Vector3d w = estimate_.w_WB_B;  // the rate loops keep the newest gyro
    estimate_ = estimator_.Estimate();
    estimate_.w_WB_B = w;
  }
  return &vision_->last_frame();
}

void FlightStack::OnVehicleStatus(const msgs::VehicleStatus& status) {
  last_status_t_ = status.t_sample;
  rc_link_ = status.rc_link_ok;
  return_switch_ = status.return_home_switch;
  fc_failing_motor_ = status.motor_failing ? status.failing_motor : -1;
  thrust_from_status_ = true;
  status_thrust_ratio_ = status.thrust_ratio;
}

void FlightStack::OnImu(const msgs::ImuSample& imu) {
  health_.OnImu(imu);
  // Mean of the samples since the last filter step, stamped with the newest.
  if (imu_accumulated_ == 0) {
    imu_sum_ = imu;
  } else {
    imu_sum_.specific_force_B += imu.specific_force_B;
    imu_sum_.w_WB_B += imu.w_WB_B;
    imu_sum_.t_sample = imu.t_sample;
    imu_sum_.accel_clipped = static_cast<std::uint8_t>(imu_sum_.accel_clipped | imu.accel_clipped);
  }
  if (++imu_accumulated_ < imu_per_filter_step_) return;
  const double n = imu_accumulated_;
  imu_sum_.specific_force_B /= n;
  imu_sum_.w_WB_B /= n;
  imu_accumulated_ = 0;
  estimator_.OnImu(imu_sum_);
  estimate_ = estimator_.Estimate();
  // The rate loops want the newest gyro, not the mean over the last steps.
  if (estimator_.initialized()) estimate_.w_WB_B = imu.w_WB_B - estimator_.eskf().gyro_bias();
}

void FlightStack::OnGps(const msgs::GpsFix& fix) {
  gps_fix_ = fix.has_fix;
  estimator_.OnGps(fix);
}

void FlightStack::RunAutopilot(msgs::TimeNs t) {
  const double dt = last_autopilot_t_ < 0 ? 0.0 : msgs::ToSeconds(t - last_autopilot_t_);
  last_autopilot_t_ = t;
  if (!estimator_.initialized()) {
    estimator_.SetStationary(true);
    return;
  }
  if (initialized_at_ < 0) initialized_at_ = t;
  if (mission_.state() == msgs::NavState::kIdle) {
    if (msgs::ToSeconds(t - initialized_at_) < params_.arm_delay_s) return;
    mission_.Start(t, estimate_.p_WB.head<2>());
  }
  // A flight controller of its own reports its thrust; in one stack it is the motors'.
  const double thrust_ratio =
      thrust_from_status_ ? status_thrust_ratio_ : ThrustOverHover(motors_.power, params_.gains.stabiliser.hover_power);
  const bool spoofed = vision_ && vision_->spoofing_detected();
  LinkState link{gps_fix_ && !spoofed, rc_link_, thrust_ratio < 0.5, spoofed};
  link.rc_mode = rc_.mode;
  link.return_switch = return_switch_;
  mission_.Update(estimate_, link, t, dt);
  GuardHeadway(t);
  JudgeHealth(t);
  const MissionOutput& out = mission_.output();
  // On the ground before the climb and after touchdown, the vehicle stands still.
  estimator_.SetStationary(!out.motors_enabled);
  if (msgs::IsManual(out.state)) {
    FlyManual(out.state, t);
    return;
  }
  manual_mode_ = msgs::NavState::kIdle;
  autopilot_.SetDestination(out.destination_W);
  control_ = autopilot_.Update(estimate_, t);
  control_.height_m = out.height_setpoint_m;  // the ramped height, straight to the stabiliser
  control_.max_thrust_ratio = out.max_thrust_ratio;
  control_.maybe_landed = out.maybe_landed;
  const bool lifting_off = out.state == msgs::NavState::kTakeoff && estimate_.p_WB.z() < params_.liftoff_height_m;
  if (lifting_off || out.maybe_landed) {
    // Still on (or just above) the ground, or back on it: level, with nothing winding up.
    // On the ground the ground holds the attitude; a lean kept from the air (into the
    // wind) or asked for by an estimate drifting without aiding would only make the
    // motors fight it, tipping the vehicle onto two legs.
    autopilot_.Reset();
    control_.roll = 0.0;
    control_.pitch = 0.0;
  }
}

void FlightStack::FlyManual(msgs::NavState mode, msgs::TimeNs t) {
  msgs::RcFrame rc = rc_;
  if (!rc_link_) {
    // The receiver has nothing: hold (centred sticks) until the mission decides.
    rc.roll = rc.pitch = rc.yaw = rc.throttle = 0.0;
  }
  if (mode != manual_mode_) {
    // A switch in flight starts the new mode's set points where the vehicle is.
    manual_.Reset(estimate_);
    position_.Reset(estimate_);
    manual_mode_ = mode;
  }
  autopilot_.Reset();  // the return, when it comes, starts its loops afresh
  if (mode == msgs::NavState::kPosition) {
    control_ = position_.Update(rc, estimate_, t);
    return;
  }
  rc.mode = mode == msgs::NavState::kStabilized ? msgs::ManualMode::kStabilized : msgs::ManualMode::kAltitude;
  control_ = manual_.Update(rc, estimate_, t, 1.0 / params_.gains.autopilot.rate_hz);
}

void FlightStack::GuardHeadway(msgs::TimeNs t) {
  const msgs::NavState s = mission_.state();
  const bool judged = s == msgs::NavState::kTakeoff || s == msgs::NavState::kOutbound || s == msgs::NavState::kHold ||
                      s == msgs::NavState::kReturn;
  const HeadwayAdvice& advice = headway_.Update(estimate_, mission_.output().destination_W.head<2>(), judged, t);
  switch (advice.action) {
    case HeadwayAction::kNone:
      return;
    case HeadwayAction::kRaiseTilt:
      autopilot_.SetMaxTilt(advice.max_tilt_rad);
      mission_.Note(t, advice.reason);
      return;
    case HeadwayAction::kDescend:
      mission_.LimitHeight(params_.mission.headway.floor_height_m);
      mission_.Note(t, advice.reason);
      return;
    case HeadwayAction::kLand:
      mission_.LandShort(estimate_, t, advice.reason, msgs::LandingReason::kWind);
      return;
  }
}

void FlightStack::JudgeHealth(msgs::TimeNs t) {
  const msgs::NavState s = mission_.state();
  const bool airborne = s == msgs::NavState::kTakeoff || s == msgs::NavState::kOutbound || s == msgs::NavState::kHold ||
                        s == msgs::NavState::kReturn || s == msgs::NavState::kDescend || msgs::IsManual(s);
  const msgs::FilterCounters& c = estimator_.eskf().counters();
  NavHealthInputs in;
  in.t = t;
  in.flying = airborne && estimate_.p_WB.z() > params_.liftoff_height_m;
  in.gps_trusted = gps_fix_ && estimator_.gps_trusted();
  in.horizontal_sigma_m = estimator_.eskf().HorizontalSigma();
  in.position_fixes = c.gps_position_accepted + c.gps_resets + c.position2d_accepted + c.position2d_resets;
  in.velocity_fixes = c.velocity2d_accepted + c.gps_velocity_accepted;
  in.gyro_bias_radps = estimator_.eskf().gyro_bias().lpNorm<Eigen::Infinity>();
  in.accel_bias_mps2 = estimator_.eskf().accel_bias().lpNorm<Eigen::Infinity>();
  in.baro_refusals = c.baro_rejected + c.baro_resets;
  in.gps_refusals = c.gps_position_rejected + c.gps_resets;
  in.odometry_refusals = c.velocity2d_rejected;
  in.mag_refusals = c.mag_rejected;
  in.motor_failing = FailingMotor() >= 0;
  flying_ = in.flying;
  if (health_.Update(in)) {
    const msgs::NavHealth& h = health_.status();
    mission_.Note(
        t, std::string("nav health: ") + msgs::ToString(h.state) + (h.reason.empty() ? "" : " (" + h.reason + ")"));
  }
  GuardFaults(t);
  GuardHomeLanding(t);
  // The lost-position failsafe acts on the monitor's judgement.
  const LostPositionGuardParams& lp = params_.mission.lost;
  const bool camera_usable =
      vision_ &&
      !(health_.status().checks & (msgs::kCheckCameraSilent | msgs::kCheckCameraFrozen | msgs::kCheckCameraExposure));
  switch (lost_.Update(health_.status().state, mission_.state(), t, camera_usable)) {
    case LostAction::kNone:
      break;
    case LostAction::kClimb:
      mission_.ClimbBy(lp.climb_m);
      mission_.Note(t, "lost: no support for the position; climbing " + Range::Text(lp.climb_m) + " m and waiting " +
                           Range::Text(lp.reacquire_s) + " s for a fix");
      break;
    case LostAction::kResume:
      mission_.ClimbBy(0.0);
      mission_.Note(t, "lost: a fix brought the position back; resuming");
      break;
    case LostAction::kLand:
      mission_.LandShort(estimate_, t, "lost: no fix in " + Range::Text(lp.reacquire_s) + " s; landing in place",
                         msgs::LandingReason::kLost);
      break;
    case LostAction::kLandBlind:
      mission_.LandShort(estimate_, t, "lost, and the camera cannot give a fix; landing in place",
                         msgs::LandingReason::kLost);
      break;
  }
}

void FlightStack::GuardHomeLanding(msgs::TimeNs t) {
  const LostPositionGuardParams& lp = params_.mission.lost;
  const std::uint32_t unsupported =
      msgs::kCheckUnfixed | msgs::kCheckUnaided | msgs::kCheckSigmaDegraded | msgs::kCheckSigmaLost;
  const bool supported = !(health_.status().checks & unsupported);
  // Already going down to home when the fixes stop: it lands where it is, and says so.
  if (lp.enabled && !supported && mission_.state() == msgs::NavState::kDescend &&
      mission_.landing_reason() == msgs::LandingReason::kHome) {
    mission_.LoseHomeLanding(t, "lost: no fix on the way down to home; landing where it is");
  }
  if (!lp.enabled || !mission_.over_home() || supported) {
    home_wait_since_ = -1;
    return;
  }
  if (home_wait_since_ < 0) {
    home_wait_since_ = t;
    mission_.Note(
        t, "lost: over home with no fix to confirm it; waiting up to " + Range::Text(lp.reacquire_s) + " s for one");
  }
  if (msgs::ToSeconds(t - home_wait_since_) < lp.reacquire_s) {
    mission_.RestartHomeHold(t);
    return;
  }
  mission_.LandShort(estimate_, t,
                     "lost: no fix over home in " + Range::Text(lp.reacquire_s) + " s; landing where it is",
                     msgs::LandingReason::kLost);
}

void FlightStack::GuardFaults(msgs::TimeNs t) {
  const FaultFailsafeParams& p = params_.mission.faults;
  if (!p.enabled) return;
  const std::uint32_t checks = health_.status().checks;
  // (Not for kCheckMagInconsistent: the gate already refuses what disagrees.)
  const bool mag_bad = checks & (msgs::kCheckMagStuck | msgs::kCheckMagSilent | msgs::kCheckMagImplausible);
  const bool baro_bad = checks & msgs::kCheckBaroStuck;
  if (p.exclude_mag && mag_bad != mag_excluded_) {
    mag_excluded_ = mag_bad;
    estimator_.ExcludeMag(mag_bad);
    mission_.Note(t, mag_bad ? "sensor failsafe: magnetometer left out of the filter"
                             : "sensor failsafe: magnetometer back in the filter");
  }
  if (p.exclude_baro && baro_bad != baro_excluded_) {
    baro_excluded_ = baro_bad;
    estimator_.ExcludeBaro(baro_bad);
    mission_.Note(t, baro_bad ? "sensor failsafe: barometer left out of the filter"
                              : "sensor failsafe: barometer back in the filter");
  }
  if (fault_landing_ || !flying_) {
    critical_failing_since_ = -1;
    return;
  }
  if (FailingMotor() >= 0) {
    fault_landing_ = true;
    autopilot_.SetMaxTilt(std::min(params_.gains.autopilot.max_tilt_rad, p.motor_max_tilt_deg * kRadPerDeg));
    mission_.LandShort(
        estimate_, t,
        "motor failsafe: motor " + std::to_string(FailingMotor()) + " not giving its thrust; landing in place",
        msgs::LandingReason::kMotor);
    return;
  }
  // On a companion the barometer comes over the link with the flight controller's status:
  // a barometer silent while the status is too is the link's silence (the command-loss
  // failsafe's business), not the barometer's.
  const bool link_quiet = thrust_from_status_ && msgs::ToSeconds(t - last_status_t_) > params_.health.silent_after_s;
  const std::uint32_t critical = msgs::kCheckImuStuck | msgs::kCheckImuSilent | msgs::kCheckGyroNoisy |
                                 msgs::kCheckBaroStuck |
                                 (link_quiet ? 0u : static_cast<std::uint32_t>(msgs::kCheckBaroSilent));
  if (!(checks & critical)) {
    critical_failing_since_ = -1;
    return;
  }
  if (critical_failing_since_ < 0) critical_failing_since_ = t;
  if (msgs::ToSeconds(t - critical_failing_since_) < p.critical_after_s) return;
  fault_landing_ = true;
  mission_.LandShort(estimate_, t, "sensor failsafe: " + msgs::NavCheckNames(checks & critical) + "; landing in place",
                     msgs::LandingReason::kSensor);
}

const msgs::MotorCommand& FlightStack::RunStabiliser(msgs::TimeNs t) {
  motors_.t_sample = t;
  if (!mission_.output().motors_enabled) {
    // Nothing may wind up while the vehicle sits on the ground: not the stabiliser,
    // not the autopilot's (incremental, in the paper profile) acceleration layers.
    motors_.power.fill(0.0);
    stabiliser_.Reset();
    autopilot_.Reset();
    return motors_;
  }
  motors_ = stabiliser_.Update(estimate_, control_, t);
  motor_monitor_.Observe(motors_, flying_);
  return motors_;
}

msgs::NavTelemetry FlightStack::Telemetry() const {
  msgs::NavTelemetry t;
  t.t_sample = estimate_.t_sample;
  t.estimate = estimate_;
  t.mode = mission_.state();
  t.destination_W = mission_.output().destination_W;
  t.home_W = mission_.home_W();
  t.gps_trusted = gps_fix_ && estimator_.gps_trusted();
  t.jammed = mission_.jammed();
  t.frame_origin = FrameOrigin();
  t.landing = mission_.landing_reason();
  t.health = health_.status().state;
  return t;
}

msgs::NavReport FlightStack::Report() const {
  msgs::NavReport r;
  r.filter = estimator_.eskf().counters();
  r.events = mission_.events();
  r.frame_origin = FrameOrigin();
  if (vision_) {
    r.has_vision = true;
    r.vision = vision_->stats();
    r.map = vision_->map().Stats();
    r.map_points_W.reserve(r.map.points);
    for (const auto& [key, cell] : vision_->map().cells()) {
      for (const MapPoint& p : cell) r.map_points_W.push_back(p.p_W);
    }
  }
  return r;
}

void FlightStack::LoadMap(const std::string& path) {
  if (!vision_) throw BadInput("--map-in: the scenario's camera is off, so the nav has no map to load into");
  vision_->SetMap(GridMap::Load(path));
}

void FlightStack::SaveMap(const std::string& path) const {
  if (vision_) vision_->map().Save(path);
}

msgs::NavFrameOrigin FlightStack::FrameOrigin() const {
  return estimator_.frame_from_gps() ? msgs::NavFrameOrigin::kGps : msgs::NavFrameOrigin::kTakeoff;
}

}  // namespace boomerang::nav

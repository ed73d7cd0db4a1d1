#include "rig/trial.h"

#include <cmath>

#include "nav/flight_stack.h"
#include "physics/sensors/barometer.h"
#include "physics/sensors/gps.h"
#include "physics/sensors/gps_spoofer.h"
#include "physics/sensors/imu.h"
#include "physics/sensors/jammer.h"
#include "physics/sensors/magnetometer.h"
#include "physics/sensors/rc_link.h"
#include "physics/world.h"
#include "rig/base/msgs/topics.h"
#include "rig/base/rng.h"
#include "rig/bus.h"
#include "rig/camera_task.h"
#include "rig/clock.h"
#include "rig/faults/fault_injector.h"
#include "rig/flight_metrics.h"
#include "rig/pilot/pilot_model.h"
#include "rig/pilot/scripted_pilot.h"
#include "rig/rate.h"
#include "rig/state_hash.h"
#include "rig/two_computers.h"

namespace boomerang::rig {

namespace {
constexpr double kDegToRad = 0.017453292519943295;
namespace topics = msgs::topics;

std::int64_t LatencyTicks(msgs::TimeNs latency_ns, msgs::TimeNs tick_ns) {
  return (latency_ns + tick_ns / 2) / tick_ns;
}

FaultRates RatesOf(const Scenario& s) {
  FaultRates r;
  r.imu_hz = s.sensors.imu.rate_hz;
  r.mag_hz = s.sensors.magnetometer.rate_hz;
  r.baro_hz = s.sensors.barometer.rate_hz;
  r.gps_hz = s.sensors.gps.rate_hz;
  r.rc_hz = s.sensors.rc.rate_hz;
  r.camera_hz = s.camera.params.rate_hz;
  return r;
}

// The synthetic pilot's flight for this trial (its own stream), or none.
PilotPlan PlanFor(const Scenario& s, std::uint64_t seed) {
  if (!s.pilot.model.enabled) return {};
  return PlanPilotFlight(s.pilot.model, s.nav.manual, s.home.position_m, s.home.yaw_deg * kDegToRad,
                         Rng::Stream(seed, "pilot"));
}

// The scenario's jammer; with a synthetic pilot's jammer_at_end, switched on no earlier
// than the end of its planned path.
physics::JammerParams JammerFor(const Scenario& s, const PilotPlan& plan) {
  physics::JammerParams j = s.jammer;
  if (s.pilot.model.enabled && s.pilot.model.jammer_at_end) j.start_time_s = std::max(j.start_time_s, plan.path_end_s);
  return j;
}

// The landing reasons that are a failsafe's (a sign the nav noticed a fault), not the
// mission's own plan.
bool IsFailsafe(const std::string& reason) {
  return reason == "wind" || reason == "lost" || reason == "sensor" || reason == "motor" || reason == "command_loss";
}
}  // namespace

struct Trial::Impl {
  Impl(const Scenario& s, std::uint64_t trial_seed, TrialOptions opt)
      : scenario(s),
        seed(trial_seed),
        options(opt),
        clock(s.physics_rate_hz),
        world(s.airframe, s.environment, clock.dt_s(), Rng::Stream(seed, "turbulence"),
              Eigen::Vector3d(s.home.position_m.x(), s.home.position_m.y(), 0.0), s.home.yaw_deg * kDegToRad),
        imu(s.sensors.imu, Rng::Stream(seed, "imu")),
        mag(s.sensors.magnetometer, Rng::Stream(seed, "magnetometer")),
        baro(s.sensors.barometer, Rng::Stream(seed, "barometer")),
        gps(s.sensors.gps, Rng::Stream(seed, "gps")),
        pilot_plan(PlanFor(s, trial_seed)),
        rc(s.sensors.rc),
        jammer(JammerFor(s, pilot_plan)),
        spoofer(s.spoofer),
        stack(s.nav),
        faults(s.faults, trial_seed, RatesOf(s)),
        imu_rate("imu", s.sensors.imu.rate_hz, s.physics_rate_hz),
        mag_rate("magnetometer", s.sensors.magnetometer.rate_hz, s.physics_rate_hz),
        baro_rate("barometer", s.sensors.barometer.rate_hz, s.physics_rate_hz),
        gps_rate("gps", s.sensors.gps.rate_hz, s.physics_rate_hz),
        rc_rate("rc", s.sensors.rc.rate_hz, s.physics_rate_hz),
        autopilot_rate("autopilot", s.nav.gains.autopilot.rate_hz, s.physics_rate_hz),
        stabiliser_rate("stabiliser", s.nav.gains.stabiliser.rate_hz, s.physics_rate_hz),
        record_rate("record", s.record.rate_hz, s.physics_rate_hz),
        imu_topic(topics::kImu, 0),
        mag_topic(topics::kMagnetometer, 0),
        baro_topic(topics::kBarometer, 0),
        gps_topic(topics::kGpsFix, LatencyTicks(gps.latency_ns(), clock.tick_ns())),
        rc_topic(topics::kRc, 0),
        motors_topic(topics::kMotors, 0),
        end_tick(clock.TicksFor(s.duration_s)) {
    // The home frame (the nav's): origin at the body's resting position on the ground.
    home_W = world.truth().p_WB;
    if (s.camera.enabled || !options.video_path.empty()) {
      camera = std::make_unique<CameraTask>(s.camera.params, s.world, Rng::Stream(seed, "camera"),
                                            Eigen::Vector3d::Zero(), options.video_path);
      camera_rate = TaskRate("camera", s.camera.params.rate_hz, s.physics_rate_hz);
    }
    if (options.record_trajectory) recorder.Reserve(static_cast<std::size_t>(s.duration_s * s.record.rate_hz) + 1);
    if (camera) result.vision_log.reserve(static_cast<std::size_t>(s.duration_s * s.camera.params.rate_hz) + 1);
    if (!options.map_in.empty()) stack.LoadMap(options.map_in);
    if (s.timing.two_computers()) {
      two = std::make_unique<TwoComputers>(s, seed, stack, timing);
      if (!faults.empty()) two->SetFaults(&faults);
      companion_imu = std::make_unique<physics::Imu>(s.sensors.imu, Rng::Stream(seed, "companion_imu"));
      companion_imu_topic = std::make_unique<Topic<msgs::ImuSample>>(topics::kImu, 0);
      // The frame reaches the companion's memory after the camera's readout and driver.
      delayed_camera_topic = std::make_unique<Topic<msgs::Image>>(
          topics::kCamera, LatencyTicks(msgs::FromSeconds(s.timing.compute.camera_latency_s), clock.tick_ns()), 64);
    }
    if (s.stick_timeline) pilot = std::make_shared<ScriptedPilot>(s.stick_timeline, s.pilot.interpolation);
    if (s.pilot.model.enabled) {
      pilot = std::make_shared<ScriptedPilot>(
          std::make_shared<const StickTimeline>(StickTimeline::FromRows(pilot_plan.rows)), StickInterpolation::kLinear);
      result.pilot_rows = pilot_plan.rows;
    }
    if (options.transmitter) pilot = options.transmitter;
    if (camera) timing.Reserve(static_cast<std::size_t>(s.duration_s * (two ? 300.0 : s.camera.params.rate_hz)) + 1);
  }

  // The nav frame is the GPS's ENU once it has had a fix; before (or without) one it is
  // centred on the take-off point.
  Eigen::Vector2d NavToWorld(msgs::NavFrameOrigin origin) const {
    return origin == msgs::NavFrameOrigin::kGps ? Eigen::Vector2d::Zero() : Eigen::Vector2d(home_W.head<2>());
  }

  void HashTruth(const physics::Truth& tr) {
    hash.Add(tr.p_WB.x());
    hash.Add(tr.p_WB.y());
    hash.Add(tr.p_WB.z());
    hash.Add(tr.q_WB.w());
    hash.Add(tr.q_WB.x());
    hash.Add(tr.q_WB.y());
    hash.Add(tr.q_WB.z());
    hash.Add(tr.v_WB.x());
    hash.Add(tr.v_WB.y());
    hash.Add(tr.v_WB.z());
    hash.Add(tr.w_WB_B.x());
    hash.Add(tr.w_WB_B.y());
    hash.Add(tr.w_WB_B.z());
    for (double rpm : tr.motor_rpm) hash.Add(rpm);
  }

  void Record(const physics::Truth& tr) {
    const msgs::NavTelemetry nav = stack.Telemetry();
    const msgs::NavEstimate& est = nav.estimate;
    const Eigen::Vector3d& destination = nav.destination_W;
    FlightSample fs;
    fs.t = tr.t;
    fs.p_true = tr.p_WB - home_W;
    fs.v_true = tr.v_WB;
    // The nav frame horizontally (see NavToWorld), height above take-off vertically.
    const Eigen::Vector2d o = NavToWorld(nav.frame_origin);
    const Eigen::Vector3d est_W(est.p_WB.x() + o.x(), est.p_WB.y() + o.y(), est.p_WB.z() + home_W.z());
    const Eigen::Vector3d destination_W(destination.x() + o.x(), destination.y() + o.y(), destination.z() + home_W.z());
    fs.p_est = est_W - home_W;
    // What the mission asks for, relative to the take-off point the nav believes in, is
    // judged against the true take-off point: the user asked for "10 m above home".
    const Eigen::Vector2d& nav_home = nav.home_W;
    fs.destination = Eigen::Vector3d(destination.x() - nav_home.x(), destination.y() - nav_home.y(), destination.z());
    fs.p_est_nav = Eigen::Vector3d(est.p_WB.x() - nav_home.x(), est.p_WB.y() - nav_home.y(), est.p_WB.z());
    fs.mode = nav.mode;
    // The nav's decision to land somewhere, and a later one that replaces it (a descent
    // to home that lost its fix becomes a landing in place).
    const char* failsafe = nullptr;
    const bool replaces = landing.reason == "home" && nav.landing == msgs::LandingReason::kLost;
    if (nav.landing != msgs::LandingReason::kNone && (landing.reason.empty() || replaces)) {
      NoteLandingDecision(msgs::ToString(nav.landing), tr);
      if (IsFailsafe(landing.reason)) failsafe = landing.reason.c_str();
    }
    if (!faults.empty()) faults.ObserveNav(tr.t, stack.health().checks, failsafe);
    fs.gps_fix = nav.gps_trusted;
    ObserveHealth(nav.health, tr);
    fs.jammed = nav.jammed;
    metrics.Observe(fs);
    if (options.record_trajectory) {
      msgs::NavEstimate world_est = est;
      world_est.p_WB = est_W;
      TrajectoryRow row = MakeRow(tr, world_est, fs.gps_fix, fs.mode, destination_W);
      row.nav_status = nav.health;
      recorder.Add(row);
    }
  }

  // Returns false once the trial has ended.
  bool Step() {
    if (ended) return false;
    // 1 physics, 2 sensors due this tick
    const physics::Truth& tr = StepPhysics();
    const std::int64_t tick = clock.tick();
    PublishSensors(tr, tick);
    // 3 camera, 4 the flight software, in the scenario's timing
    if (two) {
      StepTwoComputers(tr, tick);
    } else {
      StepOneStack(tr, tick);
    }
    // 5 record, metrics, end conditions
    if (record_rate.Due(tick)) {
      Record(tr);
      if (two) ObserveAttitudes(tr);
    }
    CheckEnd(tr, tick);
    return !ended;
  }

  // 1 one physics step; the clock and the truth's hash follow it.
  const physics::Truth& StepPhysics() {
    if (!faults.empty()) {
      for (int i = 0; i < msgs::kMotorCount; ++i) world.SetMotorFactor(i, faults.MotorFactor(i));
    }
    const physics::Truth& tr = world.Step(motors.power);
    clock.Advance();
    HashTruth(tr);
    return tr;
  }

  // 3 a frame is due (the camera on, its rate, and no fault keeping it from being taken).
  bool CameraDue(std::int64_t tick, msgs::TimeNs t) { return camera && camera_rate.Due(tick) && faults.CameraTakes(t); }

  // 2 the sensors due this tick, onto their topics (with two computers, the companion's
  // own IMU beside the FC's).
  void PublishSensors(const physics::Truth& tr, std::int64_t tick) {
    const msgs::TimeNs t = tr.t;
    jammer.Observe(tr.p_WB, t);
    faults.Update(t);
    // Each sample through the faults on its sensor (the companion's IMU is hardware of
    // its own: the IMU faults are the flight controller's).
    if (imu_rate.Due(tick)) {
      msgs::ImuSample m = imu.Sample(tr);
      if (faults.Imu(&m)) imu_topic.Publish(m, tick);
      if (companion_imu) companion_imu_topic->Publish(companion_imu->Sample(tr), tick);
    }
    if (mag_rate.Due(tick)) {
      msgs::MagSample m = mag.Sample(tr);
      if (faults.Mag(&m)) mag_topic.Publish(m, tick);
    }
    if (baro_rate.Due(tick)) {
      msgs::BaroSample m = baro.Sample(tr);
      if (faults.Baro(&m)) baro_topic.Publish(m, tick);
    }
    if (gps_rate.Due(tick)) {
      msgs::GpsFix m = spoofer.Apply(gps.Sample(tr, jammer.JamsGps(tr.p_WB, t)));
      if (faults.Gps(&m)) gps_topic.Publish(m, tick);
    }
    if (rc_rate.Due(tick)) {
      const msgs::RcFrame sent = pilot ? pilot->Transmit(t) : msgs::RcFrame{};
      msgs::RcFrame m = rc.Sample(tr, jammer.JamsRc(tr.p_WB, t), sent);
      if (faults.Rc(&m)) rc_topic.Publish(m, tick);
    }
  }

  // The ideal timing: one flight stack, every message delivered the tick it is sent, the
  // vision thinking in zero time.
  void StepOneStack(const physics::Truth& tr, std::int64_t tick) {
    const msgs::TimeNs t = tr.t;
    // 3 camera: the frame shares the task's buffer; it is delivered this same tick.
    // A fault may keep the frame from being taken (off, intermittent) or change it.
    if (CameraDue(tick, t)) {
      msgs::Image frame;
      if (faults.Image(camera->Capture(tr), &frame)) camera_topic.Publish(frame, tick);
    }

    // 4 nav: messages in a fixed topic order, then the control tasks due.
    imu_topic.Deliver(tick, [this](const msgs::ImuSample& m) { stack.OnImu(m); });
    mag_topic.Deliver(tick, [this](const msgs::MagSample& m) { stack.OnMag(m); });
    baro_topic.Deliver(tick, [this](const msgs::BaroSample& m) { stack.OnBaro(m); });
    gps_topic.Deliver(tick, [this](const msgs::GpsFix& m) { stack.OnGps(m); });
    rc_topic.Deliver(tick, [this](const msgs::RcFrame& m) { stack.OnRc(m); });
    camera_topic.Deliver(tick, [this, &tr](const msgs::Image& m) {
      const msgs::VisionFrameReport* frame = stack.OnImage(m);
      if (frame) LogFrame(*frame, tr);
      LogZeroTimeFrame(m.t_sample, frame && frame->processed);
    });
    if (autopilot_rate.Due(tick)) stack.RunAutopilot(t);
    if (stabiliser_rate.Due(tick)) motors_topic.Publish(stack.RunStabiliser(t), tick);
    motors_topic.Deliver(tick, [this](const msgs::MotorCommand& m) { motors = m; });
  }

  // Two computers (docs/timing.md): the sensors where they are wired, the link between
  // the flight controller and the companion, the companion's vision taking time.
  void StepTwoComputers(const physics::Truth& tr, std::int64_t tick) {
    const msgs::TimeNs t = tr.t;
    // 3 camera, on the companion's CSI: the frame arrives after the camera's latency, a
    // copy of its own (the task's buffer is drawn over by the next frame)
    msgs::Image m;
    if (CameraDue(tick, t) && faults.Image(camera->Capture(tr), &m)) {
      delayed_camera_topic->Publish(msgs::Image{m.t_sample, m.pixels.clone()}, tick);
    }

    // 4 the flight controller: its sensors, what came up the link, its stabiliser
    imu_topic.Deliver(tick, [this](const msgs::ImuSample& m) { two->OnFcImu(m); });
    mag_topic.Deliver(tick, [this, t](const msgs::MagSample& m) { two->OnMag(m, t); });
    baro_topic.Deliver(tick, [this, t](const msgs::BaroSample& m) { two->OnBaro(m, t); });
    gps_topic.Deliver(tick, [this, t](const msgs::GpsFix& m) { two->OnGps(m, t); });
    rc_topic.Deliver(tick, [this](const msgs::RcFrame& m) { two->OnRc(m); });
    if (const msgs::MotorCommand* m = two->StepFlightController(tick, t)) motors_topic.Publish(*m, tick);
    motors_topic.Deliver(tick, [this](const msgs::MotorCommand& m) { motors = m; });
    ObserveFailsafe(tr);

    // 5 the companion: its IMU, the frames, what came down the link, its autopilot
    companion_imu_topic->Deliver(tick, [this](const msgs::ImuSample& m) { two->OnCompanionImu(m); });
    delayed_camera_topic->Deliver(tick, [this, t](const msgs::Image& m) { two->OnFrame(m, t); });
    if (const msgs::VisionFrameReport* frame = two->StepCompanion(tick, t)) LogFrame(*frame, tr);
  }

  // How long the nav judged itself degraded or lost, and when it first did (at the
  // record rate).
  void ObserveHealth(msgs::NavHealthState h, const physics::Truth& tr) {
    const double t = msgs::ToSeconds(tr.t);
    if (h == msgs::NavHealthState::kDegraded) {
      ++health_degraded_rows;
      if (health_first_degraded_s < 0) health_first_degraded_s = t;
    } else if (h == msgs::NavHealthState::kLost) {
      ++health_lost_rows;
      if (health_first_lost_s < 0) health_first_lost_s = t;
    }
  }

  // The first decision to land somewhere, where the vehicle truly was then.
  void NoteLandingDecision(const char* reason, const physics::Truth& tr) {
    landing.reason = reason;
    landing.t_s = msgs::ToSeconds(tr.t);
    landing.p_W = tr.p_WB.head<2>();
  }

  // When the flight controller's command-loss failsafe flew the vehicle.
  void ObserveFailsafe(const physics::Truth& tr) {
    const msgs::TimeNs t = tr.t;
    const nav::CommandFailsafeState now = two->flight_controller().failsafe_state();
    // Its descent is a decision to land where the vehicle is (unless the mission had
    // already decided).
    if (now == nav::CommandFailsafeState::kDescend && landing.reason.empty()) NoteLandingDecision("command_loss", tr);
    if (now != nav::CommandFailsafeState::kNominal) {
      if (failsafe_state == nav::CommandFailsafeState::kNominal) {
        ++failsafe_engagements;
        if (failsafe_first_t < 0) failsafe_first_t = t;
      }
      failsafe_ticks += 1;
    } else if (failsafe_state != nav::CommandFailsafeState::kNominal) {
      failsafe_restored_t = t;
    }
    failsafe_state = now;
  }

  // A frame in the ideal timing: processed the tick it was taken, in zero time.
  void LogZeroTimeFrame(msgs::TimeNs t, bool processed) {
    TimingRow row;
    row.kind = TimingKind::kFrame;
    row.topic = topics::kCamera;
    row.t_capture = row.t_start = row.t_end = t;
    row.processed = processed;
    timing.Add(row);
  }

  // What the flight controller's small filter costs in attitude, against the companion's
  // ESKF: the tilt error of each, RMS over the recorded steps in flight.
  void ObserveAttitudes(const physics::Truth& tr) {
    if (tr.on_ground) return;
    const Eigen::Vector3d up_true = tr.q_WB * Eigen::Vector3d::UnitZ();
    auto tilt_error = [&](const Eigen::Quaterniond& q) {
      const Eigen::Vector3d up = q * Eigen::Vector3d::UnitZ();
      return std::atan2(up.cross(up_true).norm(), up.dot(up_true));
    };
    const double fc = tilt_error(two->flight_controller().estimate().q_WB);
    const double companion = tilt_error(stack.estimate().q_WB);
    fc_tilt_sq += fc * fc;
    companion_tilt_sq += companion * companion;
    ++tilt_samples;
  }

  void LogFrame(const msgs::VisionFrameReport& o, const physics::Truth& tr) {
    VisionLogRow r;
    r.t = msgs::ToSeconds(o.t);
    r.height_true_m = tr.p_WB.z() - home_W.z();
    r.gps_good = o.gps_good;
    r.flying = o.flying;
    r.features = o.features;
    r.localised = o.localised;
    r.fix_accepted = o.fix_accepted;
    r.fix_fused = o.fix_fused;
    r.odometry = o.odometry;
    r.matches = o.matches;
    r.inliers = o.inliers;
    r.reason = o.reason;
    r.mean_dn = o.mean_dn;
    r.contrast_dn = o.contrast_dn;
    r.fix_scale = o.fix_scale;
    const msgs::NavTelemetry nav = stack.Telemetry();
    const Eigen::Vector2d est_home = nav.estimate.p_WB.head<2>() - nav.home_W;
    r.error_m = (est_home - (tr.p_WB - home_W).head<2>()).norm();
    result.vision_log.push_back(std::move(r));
  }

  void CheckEnd(const physics::Truth& tr, std::int64_t tick) {
    const bool finite = std::isfinite(tr.p_WB.sum() + tr.v_WB.sum()) && std::isfinite(stack.estimate().p_WB.sum());
    if (!finite) {
      End("aborted", "diverged: NaN in the state");
    } else if (tr.crashed) {
      End("crashed", world.CrashReason());
    } else if (stack.state() == msgs::NavState::kLanded && tr.on_ground) {
      End("landed", "touchdown, motors off");
    } else if (two && two->flight_controller().failsafe_state() == nav::CommandFailsafeState::kLanded && tr.on_ground) {
      // The flight controller landed on its own (the link gone): the companion, cut off,
      // may never hear of it.
      End("landed", "touchdown on the flight controller's failsafe, motors off");
    } else if (stack.state() == msgs::NavState::kAborted) {
      End("aborted", "the nav aborted the mission");
    } else if (tick >= end_tick) {
      End("timeout", "duration_s reached");
    }
  }

  void End(const char* outcome, std::string reason) {
    ended = true;
    result.outcome = outcome;
    result.outcome_reason = std::move(reason);
  }

  TrialResult Finish() {
    const physics::Truth& tr = world.truth();
    if (!options.record_trajectory || recorder.rows().empty() || recorder.rows().back().t != msgs::ToSeconds(tr.t)) {
      Record(tr);  // the final state is always part of the metrics and the CSV
    }
    if (!ended) End("aborted", "stopped before the end");
    result.scenario = scenario.name;
    result.seed = seed;
    result.state_hash = hash.Hex();
    result.sim_time_s = msgs::ToSeconds(tr.t);
    result.ticks = clock.tick();
    result.home_error_m = (tr.p_WB - home_W).head<2>().norm();
    result.home_W = home_W.head<2>();
    result.ending = ClassifyEnding(tr.p_WB.head<2>(), home_W.head<2>(), scenario.success_radius_m, landing,
                                   result.outcome == "crashed");
    result.metrics = metrics.Summary();
    const msgs::NavReport report = stack.Report();
    // What the filter refused or had to reset: a healthy flight shows few.
    const msgs::FilterCounters& fc = report.filter;
    result.metrics["filter"] = {{"baro_rejected", fc.baro_rejected},
                                {"baro_resets", fc.baro_resets},
                                {"gps_position_rejected", fc.gps_position_rejected},
                                {"gps_resets", fc.gps_resets},
                                {"accel_clipped_steps", fc.accel_clipped_steps}};
    result.events = report.events;
    result.faults = faults.records();
    result.fault_events = faults.events();
    const double row_s = 1.0 / scenario.record.rate_hz;
    result.metrics["nav_health"] = {{"degraded_s", std::round(1e3 * row_s * health_degraded_rows) / 1e3},
                                    {"lost_s", std::round(1e3 * row_s * health_lost_rows) / 1e3},
                                    {"first_degraded_at_s", health_first_degraded_s},
                                    {"first_lost_at_s", health_first_lost_s},
                                    {"at_end", msgs::ToString(stack.health().state)}};
    if (options.record_trajectory) result.trajectory = recorder.rows();
    if (camera) {
      result.camera_frames = camera->frames();
      result.camera_backend = camera->backend_name();
      result.video_path = camera->video_path();
    }
    if (report.has_vision) AddVisionMetrics(report);
    if (camera || two) {
      const nlohmann::json tj = timing.Summary();
      for (auto it = tj.begin(); it != tj.end(); ++it) result.metrics[it.key()] = it.value();
      result.timing = timing.rows();
    }
    if (two) AddTwoComputerMetrics();
    return result;
  }

  void AddTwoComputerMetrics() {
    nlohmann::json& m = result.metrics;
    m["timing_profile"] = NameOf(kTimingProfileNames, scenario.timing.profile);
    constexpr double kRadToDeg = 57.29577951308232;
    auto rms_deg = [&](double sum_sq) {
      return tilt_samples > 0 ? std::round(1e3 * kRadToDeg * std::sqrt(sum_sq / tilt_samples)) / 1e3 : 0.0;
    };
    m["fc_tilt_rms_deg"] = rms_deg(fc_tilt_sq);
    m["companion_tilt_rms_deg"] = rms_deg(companion_tilt_sq);
    const link::LinkStats& d = two->downlink().stats();
    const link::LinkStats& u = two->uplink().stats();
    auto link_json = [](const link::LinkStats& st) {
      return nlohmann::json{{"sent", st.sent},
                            {"delivered", st.delivered},
                            {"lost", st.lost},
                            {"corrupt", st.corrupt},
                            {"overflow", st.overflow},
                            {"outage", st.outage},
                            {"bytes_sent", st.bytes_sent}};
    };
    m["link"] = {{"fc_to_companion", link_json(d)}, {"companion_to_fc", link_json(u)}};
    const std::int64_t sent = d.sent + u.sent;
    m["link"]["fault_dropped"] = two->fault_dropped();
    m["link_loss_rate"] =
        sent > 0 ? std::round(1e5 * static_cast<double>(sent - d.delivered - u.delivered) / sent) / 1e5 : 0.0;
    m["fc_failsafe"] = {{"engagements", failsafe_engagements},
                        {"time_s", msgs::ToSeconds(failsafe_ticks * clock.tick_ns())},
                        {"first_at_s", failsafe_first_t < 0 ? -1.0 : msgs::ToSeconds(failsafe_first_t)},
                        {"last_restored_at_s", failsafe_restored_t < 0 ? -1.0 : msgs::ToSeconds(failsafe_restored_t)},
                        {"state_at_end", nav::ToString(failsafe_state)}};
    // What the flight controller last heard of the companion's health (/drone/status/ros).
    m["fc_heard_nav_health"] = msgs::ToString(two->flight_controller().companion_health());
  }

  void AddVisionMetrics(const msgs::NavReport& report) {
    const msgs::VisionStats& st = report.vision;
    nlohmann::json& m = result.metrics;
    // Of the frames taken in flight with no (trusted) GPS, those with a map fix the
    // filter took.
    m["fix_rate"] = st.frames_without_gps > 0
                        ? std::round(1e4 * static_cast<double>(st.fixes_without_gps) / st.frames_without_gps) / 1e4
                        : 0.0;
    m["frames_without_gps"] = st.frames_without_gps;
    m["map_fixes"] = st.map_fixes;
    m["map_fixes_refused"] = st.map_fixes_refused;
    m["filter_refusals"] = st.filter_refusals;
    m["position_resets"] = st.resets;
    m["odometry_fixes"] = st.odometry_fixes;
    if (st.spoof_detected_at_s >= 0.0) m["spoof_detected_at_s"] = st.spoof_detected_at_s;
    const msgs::MapStats& ms = report.map;
    m["map_cells"] = ms.cells;
    m["map_points"] = ms.points;
    m["map_bytes"] = ms.bytes;
    // From the loss of the GPS (in flight; the take-off when there never was one) to
    // touchdown.
    double landed_t = -1.0;
    for (const msgs::MissionEvent& e : report.events) {
      if (e.to == msgs::NavState::kLanded) landed_t = msgs::ToSeconds(e.t);
    }
    if (m.contains("gps_lost_at_s") && landed_t >= m["gps_lost_at_s"].get<double>()) {
      m["time_to_home_s"] = std::round(1e3 * (landed_t - m["gps_lost_at_s"].get<double>())) / 1e3;
    }
    const Eigen::Vector2d o = NavToWorld(report.frame_origin);
    result.map_points_W.reserve(report.map_points_W.size());
    for (const Eigen::Vector2d& p : report.map_points_W) result.map_points_W.push_back(p + o);
    if (!options.map_out.empty()) stack.SaveMap(options.map_out);
  }

  const Scenario scenario;  // a copy: a trial never depends on its caller keeping the scenario alive
  std::uint64_t seed;
  TrialOptions options;
  Clock clock;
  physics::World world;
  physics::Imu imu;
  physics::Magnetometer mag;
  physics::Barometer baro;
  physics::Gps gps;
  PilotPlan pilot_plan;  // the synthetic pilot's (empty without one)
  physics::RcLink rc;
  physics::Jammer jammer;
  physics::GpsSpoofer spoofer;
  nav::FlightStack stack;
  FaultInjector faults;
  TaskRate imu_rate, mag_rate, baro_rate, gps_rate, rc_rate, autopilot_rate, stabiliser_rate, record_rate;
  Topic<msgs::ImuSample> imu_topic;
  Topic<msgs::MagSample> mag_topic;
  Topic<msgs::BaroSample> baro_topic;
  Topic<msgs::GpsFix> gps_topic;
  Topic<msgs::RcFrame> rc_topic;
  Topic<msgs::MotorCommand> motors_topic;
  Topic<msgs::Image> camera_topic{msgs::topics::kCamera, 0, 4};
  TimingLog timing;
  // Two computers only (timing.profile pc or jetson_tx2).
  std::unique_ptr<TwoComputers> two;
  std::shared_ptr<Transmitter> pilot;  // the scenario's or the caller's, if there is one
  std::unique_ptr<physics::Imu> companion_imu;
  std::unique_ptr<Topic<msgs::ImuSample>> companion_imu_topic;
  std::unique_ptr<Topic<msgs::Image>> delayed_camera_topic;
  nav::CommandFailsafeState failsafe_state = nav::CommandFailsafeState::kNominal;
  std::int64_t failsafe_engagements = 0, failsafe_ticks = 0;
  msgs::TimeNs failsafe_first_t = -1, failsafe_restored_t = -1;
  LandingDecision landing;
  std::int64_t health_degraded_rows = 0, health_lost_rows = 0;
  double health_first_degraded_s = -1.0, health_first_lost_s = -1.0;
  double fc_tilt_sq = 0.0, companion_tilt_sq = 0.0;
  std::int64_t tilt_samples = 0;
  std::unique_ptr<CameraTask> camera;
  TaskRate camera_rate;
  msgs::MotorCommand motors;
  std::int64_t end_tick;
  Eigen::Vector3d home_W = Eigen::Vector3d::Zero();
  StateHash hash;
  TrajectoryRecorder recorder;
  FlightMetrics metrics;
  bool ended = false;
  TrialResult result;
};

Trial::Trial(const Scenario& scenario, std::uint64_t seed, TrialOptions options)
    : impl_(std::make_unique<Impl>(scenario, seed, options)) {}
Trial::~Trial() = default;

bool Trial::Step() { return impl_->Step(); }
msgs::TimeNs Trial::now() const { return impl_->clock.now(); }
TrialResult Trial::Finish() { return impl_->Finish(); }

TrialResult Trial::Run() {
  while (impl_->Step()) {
  }
  return impl_->Finish();
}

}  // namespace boomerang::rig

#include "rig/two_computers.h"

#include "rig/base/msgs/topics.h"
#include "rig/base/rng.h"
#include "rig/link/wire_format.h"

namespace boomerang::rig {

namespace {
namespace topics = msgs::topics;
namespace wire = link::wire;

nav::FlightControllerParams FcParams(const Scenario& s) {
  nav::FlightControllerParams p = s.flight_controller;
  p.stabiliser = s.nav.gains.stabiliser;  // the FC runs the scenario's gain profile
  p.motors = s.nav.motors;                // and the scenario's motor monitor
  return p;
}
}  // namespace

std::vector<link::LinkBudgetEntry> CrossingTopics(const Scenario& s, bool with_imu) {
  const char* down = link::kFcToCompanion;
  const char* up = link::kCompanionToFc;
  std::vector<link::LinkBudgetEntry> t = {
      {topics::kBarometer, down, s.sensors.barometer.rate_hz, wire::kBarometerBytes},
      {topics::kMagnetometer, down, s.sensors.magnetometer.rate_hz, wire::kMagnetometerBytes},
      {topics::kPosition, down, s.sensors.gps.rate_hz, wire::kPositionBytes},
      {topics::kRotation, down, s.timing.rotation_rate_hz, wire::kRotationBytes},
      {topics::kStatusDrone, down, s.timing.status_rate_hz, wire::kVehicleStatusBytes},
      {topics::kControl, up, s.nav.gains.autopilot.rate_hz, wire::kControlBytes},
      {topics::kStatusRos, up, s.timing.status_rate_hz, wire::kNavStatusBytes},
  };
  if (s.pilot.enabled()) t.push_back({topics::kRc, down, s.timing.rc_forward_rate_hz, wire::kRcBytes});
  if (with_imu) t.push_back({topics::kImu, down, s.sensors.imu.rate_hz, wire::kImuBytes});
  return t;
}

TwoComputers::TwoComputers(const Scenario& s, std::uint64_t seed, nav::FlightStack& companion, TimingLog& log)
    : companion_(companion),
      log_(log),
      fc_(FcParams(s)),
      down_(s.link, Rng::Stream(seed, "link_fc_to_companion")),
      up_(s.link, Rng::Stream(seed, "link_companion_to_fc")),
      baro_(topics::kBarometer, wire::kBarometerBytes),
      mag_(topics::kMagnetometer, wire::kMagnetometerBytes),
      position_(topics::kPosition, wire::kPositionBytes),
      rotation_(topics::kRotation, wire::kRotationBytes),
      vehicle_status_(topics::kStatusDrone, wire::kVehicleStatusBytes),
      control_(topics::kControl, wire::kControlBytes),
      nav_status_(topics::kStatusRos, wire::kNavStatusBytes),
      rc_(topics::kRc, wire::kRcBytes),
      compute_(s.timing.compute, s.timing.compute_scale, s.camera.params.width * s.camera.params.height),
      pipeline_(compute_, companion, log),
      stabiliser_rate_("stabiliser", s.nav.gains.stabiliser.rate_hz, s.physics_rate_hz),
      autopilot_rate_("autopilot", s.nav.gains.autopilot.rate_hz, s.physics_rate_hz),
      status_rate_("status", s.timing.status_rate_hz, s.physics_rate_hz),
      rotation_rate_("rotation", s.timing.rotation_rate_hz, s.physics_rate_hz),
      rc_forward_rate_("rc_forward", s.timing.rc_forward_rate_hz, s.physics_rate_hz) {}

template <class Msg>
void TwoComputers::Send(link::LinkedTopic<Msg>& topic, const Msg& m, msgs::TimeNs t, link::SerialLink& wire) {
  msgs::TimeNs fault_delay = 0;
  if (faults_) {
    // A link fault takes the message before the wire (a cut cable, a connector making
    // and breaking contact) or holds it (a stalled driver).
    if (faults_->LinkDown() || faults_->LinkDrops()) {
      ++fault_dropped_;
      TimingRow row;
      row.kind = TimingKind::kLink;
      row.topic = topic.name();
      row.t_capture = row.t_start = row.t_end = t;
      row.dropped = true;
      row.reason = "fault";
      log_.Add(row);
      return;
    }
    fault_delay = msgs::FromSeconds(faults_->LinkDelay_s());
  }
  const link::LinkTransfer x = topic.Publish(m, t, wire, fault_delay);
  TimingRow row;
  row.kind = TimingKind::kLink;
  row.topic = topic.name();
  row.t_capture = x.t_send;
  row.t_start = x.t_start;
  row.t_end = x.t_arrival + fault_delay;
  row.dropped = x.drop != link::LinkDrop::kNone;
  row.reason = row.dropped ? link::ToString(x.drop) : "";
  row.bytes = x.frame_bytes;
  log_.Add(row);
}

void TwoComputers::OnMag(const msgs::MagSample& m, msgs::TimeNs t) {
  fc_.OnMag(m);
  Send(mag_, m, t, down_);
}

void TwoComputers::OnBaro(const msgs::BaroSample& m, msgs::TimeNs t) {
  fc_.OnBaro(m);
  Send(baro_, m, t, down_);
}

void TwoComputers::OnRc(const msgs::RcFrame& m) {
  fc_.OnRc(m);
  pilot_seen_ = pilot_seen_ || (m.link_ok && m.mode != msgs::ManualMode::kAuto);
}

void TwoComputers::OnGps(const msgs::GpsFix& m, msgs::TimeNs t) { Send(position_, m, t, down_); }

const msgs::MotorCommand* TwoComputers::StepFlightController(std::int64_t tick, msgs::TimeNs t) {
  control_.Deliver(t, [this](const msgs::AttitudeHeightCommand& c) { fc_.OnControl(c); });
  nav_status_.Deliver(t, [this](const msgs::NavStatus& s) { fc_.OnNavStatus(s); });
  if (status_rate_.Due(tick)) Send(vehicle_status_, fc_.Status(t), t, down_);
  if (rotation_rate_.Due(tick)) Send(rotation_, fc_.Rotation(t), t, down_);
  if (pilot_seen_ && rc_forward_rate_.Due(tick)) Send(rc_, fc_.rc(), t, down_);
  return stabiliser_rate_.Due(tick) ? &fc_.RunStabiliser(t) : nullptr;
}

const msgs::VisionFrameReport* TwoComputers::StepCompanion(std::int64_t tick, msgs::TimeNs t) {
  mag_.Deliver(t, [this](const msgs::MagSample& m) { companion_.OnMag(m); });
  baro_.Deliver(t, [this](const msgs::BaroSample& m) { companion_.OnBaro(m); });
  position_.Deliver(t, [this](const msgs::GpsFix& m) { companion_.OnGps(m); });
  vehicle_status_.Deliver(t, [this](const msgs::VehicleStatus& m) { companion_.OnVehicleStatus(m); });
  rc_.Deliver(t, [this](const msgs::RcFrame& m) { companion_.OnRc(m); });
  rotation_.Deliver(t, [this](const msgs::Vector3Stamped& m) { fc_rotation_ = m; });
  const msgs::VisionFrameReport* frame = pipeline_.Poll(t);
  if (autopilot_rate_.Due(tick)) {
    companion_.RunAutopilot(t);
    msgs::AttitudeHeightCommand c = companion_.control();
    c.t_sample = t;
    Send(control_, c, t, up_);
  }
  if (status_rate_.Due(tick)) Send(nav_status_, companion_.Status(t), t, up_);
  return frame;
}

}  // namespace boomerang::rig

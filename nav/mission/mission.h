#pragma once
// The mission state machine (PX4 "navigator" style): pure logic over the estimate and
// link state. Every mode change is recorded as an event with its reason.
//
// The pilot (docs/pilot.md): before the return, an RC mode switch on stabilized,
// altitude or position puts the mission in that manual state (the sticks fly; the mission
// only watches and drops breadcrumbs). It hands over to the autopilot's return when the
// link is jammed (on_jam), when the pilot flips the return switch (also on a planned
// route), when the switch goes back to auto (a scripted flight's end), or when the RC
// link alone is lost for jam_confirm_s while the pilot flies. A return is never given
// back to the sticks.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "nav/mission/breadcrumbs.h"
#include "nav/mission/land_detector.h"
#include "nav/mission/mission_params.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/status.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

struct LinkState {
  bool gps_fix = false;
  bool rc_link = false;
  // The motors give less than half the hover thrust: in the air the vehicle would be
  // falling, so with no vertical speed it stands on the ground (PX4's land detector).
  bool low_thrust = false;
  // The nav caught the GPS lying (its fixes disagree with the camera's map): counts as
  // jammed at once.
  bool gps_spoofed = false;
  // The pilot's mode switch and return-home switch, as the RC link last carried them
  // (meaningful while rc_link).
  msgs::ManualMode rc_mode = msgs::ManualMode::kAuto;
  bool return_switch = false;
};

struct MissionOutput {
  Eigen::Vector3d destination_W = Eigen::Vector3d::Zero();  // horizontal target; z = final height
  double height_setpoint_m = 0.0;                           // ramped height sent to the stabiliser
  // Cap on the collective thrust over the hover thrust (the ground-contact ramp); +inf: none.
  double max_thrust_ratio = std::numeric_limits<double>::infinity();
  // PX4's "maybe landed": ground contact with less than half the hover thrust. In the air
  // so little thrust would make the vehicle fall, so the ground holds it: fly level and
  // let nothing wind up until the touchdown is confirmed.
  bool maybe_landed = false;
  bool motors_enabled = false;
  msgs::NavState state = msgs::NavState::kIdle;
};

class Mission {
 public:
  explicit Mission(const MissionParams& params);

  // Arms and starts the take-off (called once the estimator is initialised). home_W is
  // the estimated take-off point in the nav frame; the route is relative to it.
  void Start(msgs::TimeNs t, const Eigen::Vector2d& home_W = Eigen::Vector2d::Zero());
  const Eigen::Vector2d& home_W() const { return home_W_; }
  // Advances the state machine; dt_s is the time since the previous call.
  const MissionOutput& Update(const msgs::NavEstimate& est, const LinkState& link, msgs::TimeNs t, double dt_s);

  const MissionOutput& output() const { return out_; }
  msgs::NavState state() const { return out_.state; }
  const std::vector<msgs::MissionEvent>& events() const { return events_; }
  bool jammed() const { return jammed_; }
  // Index of the route waypoint being flown to (route.size() once past the route).
  std::size_t waypoint_index() const { return waypoint_; }
  // Why it is landing where it is (kNone until it decides to land).
  msgs::LandingReason landing_reason() const { return landing_reason_; }

  // What a failsafe outside the state machine asks of it (nav/mission/headway_guard.h):
  // a note in the events (the mode unchanged), a ceiling on every height flown from now
  // on, and a landing where the vehicle is, short of its target.
  void Note(msgs::TimeNs t, std::string reason);
  void LimitHeight(double max_height_m);
  // Every height flown raised by this much from now on (0 ends a climb).
  void ClimbBy(double climb_m);
  void LandShort(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason, msgs::LandingReason why);
  // A descent to home that lost its fix: from t it is a landing in place on an
  // unsupported estimate (its reason becomes kLost; a note says so).
  void LoseHomeLanding(msgs::TimeNs t, std::string note) {
    if (out_.state != msgs::NavState::kDescend || landing_reason_ != msgs::LandingReason::kHome) return;
    landing_reason_ = msgs::LandingReason::kLost;
    Note(t, std::move(note));
  }
  // Over home, holding before the descent (home_hold_s).
  bool over_home() const { return out_.state == msgs::NavState::kReturn && home_reached_t_ >= 0; }
  // The hold over home starts again at t: the descent waits (for a fix to confirm home).
  void RestartHomeHold(msgs::TimeNs t) {
    if (over_home()) home_reached_t_ = t;
  }

 private:
  void Transition(msgs::NavState to, msgs::TimeNs t, std::string reason);
  void FlyTo(const Eigen::Vector3d& p_W);
  // Home-relative (x, y, height) -> nav frame.
  Eigen::Vector3d FromHome(const Eigen::Vector3d& p_H) const;
  bool Reached(const msgs::NavEstimate& est) const;
  void StartDescent(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason, msgs::LandingReason why);
  void DetectJamming(const LinkState& link, const msgs::NavEstimate& est, msgs::TimeNs t);
  void StartReturn(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason);
  // The pilot's switches, before the return: a manual mode, the return switch, auto again.
  void FollowPilot(const LinkState& link, const msgs::NavEstimate& est, msgs::TimeNs t);
  // The way back for return_route: retrace, nearest first, at `height`.
  void PlanRetrace(double height);

  MissionParams params_;
  LandDetector land_;
  MissionOutput out_;
  Eigen::Vector2d home_W_ = Eigen::Vector2d::Zero();
  std::vector<msgs::MissionEvent> events_;
  std::size_t waypoint_ = 0;
  msgs::TimeNs start_t_ = 0;
  msgs::TimeNs reached_t_ = -1;  // when the current target was first reached, -1 = not yet
  msgs::TimeNs links_lost_since_ = -1;
  msgs::TimeNs rc_lost_since_ = -1;  // the RC link down while the pilot flies, since
  bool piloted_ = false;             // the pilot has flown (the return retraces breadcrumbs)
  Breadcrumbs breadcrumbs_;
  msgs::TimeNs hold_since_ = 0;
  bool jammed_ = false;
  // The way home, nearest first: the outbound waypoints passed, reversed (retrace).
  std::vector<Eigen::Vector3d> return_path_;
  std::size_t return_index_ = 0;
  msgs::TimeNs home_reached_t_ = -1;
  msgs::LandingReason landing_reason_ = msgs::LandingReason::kNone;
  double max_height_m_ = std::numeric_limits<double>::infinity();
  double climb_m_ = 0.0;
};

}  // namespace boomerang::nav

// The mission with a pilot on the sticks (nav/mission/mission.h; docs/pilot.md): the
// manual states, the four hand-overs to the autopilot, the return over the path flown.
#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "nav/mission/mission.h"

using namespace boomerang;
using msgs::ManualMode;
using msgs::NavState;

namespace {
constexpr double kDt = 0.02;
constexpr msgs::TimeNs kDtNs = 20'000'000;

// The vehicle: flown by the "pilot" along a path while the mission is manual, and to the
// mission's destination (at 5 m/s) once the autopilot has it.
struct PilotedFlight {
  nav::MissionParams params;
  nav::Mission mission;
  msgs::NavEstimate est;
  msgs::TimeNs t = 0;
  std::vector<Eigen::Vector2d> track;

  explicit PilotedFlight(nav::MissionParams p) : params(p), mission(p) {
    est.position_valid = true;
    mission.Start(0);
  }
  nav::LinkState Links(ManualMode mode, bool rc = true, bool gps = true, bool return_switch = false) const {
    nav::LinkState l{gps, rc, est.p_WB.z() <= 0.0, false};
    l.rc_mode = mode;
    l.return_switch = return_switch;
    return l;
  }
  // One step with the pilot moving the vehicle by `move` (manual) or the mission flying it.
  void Step(const nav::LinkState& links, const Eigen::Vector3d& move = Eigen::Vector3d::Zero()) {
    t += kDtNs;
    const nav::MissionOutput& out = mission.Update(est, links, t, kDt);
    if (msgs::IsManual(mission.state())) {
      est.p_WB += move;
    } else {
      Eigen::Vector3d target(out.destination_W.x(), out.destination_W.y(), out.height_setpoint_m);
      Eigen::Vector3d d = target - est.p_WB;
      if (d.norm() > 5.0 * kDt) d *= 5.0 * kDt / d.norm();
      est.p_WB += d;
      est.p_WB.z() = std::max(est.p_WB.z(), 0.0);
    }
    track.push_back(est.p_WB.head<2>());
  }
  // The pilot flies straight to p at 5 m/s in `mode`.
  void PilotTo(const Eigen::Vector3d& p, ManualMode mode) {
    while ((p - est.p_WB).norm() > 1e-6) {
      Eigen::Vector3d d = p - est.p_WB;
      if (d.norm() > 5.0 * kDt) d *= 5.0 * kDt / d.norm();
      Step(Links(mode), d);
      REQUIRE(msgs::IsManual(mission.state()));
    }
  }
  std::vector<NavState> States() const {
    std::vector<NavState> s;
    for (const auto& e : mission.events()) s.push_back(e.to);
    return s;
  }
  void FlyHome(ManualMode mode, bool return_switch) {
    for (int i = 0; i < 100000 && mission.state() != NavState::kLanded; ++i) {
      Step(Links(mode, true, true, return_switch));
    }
  }
};

nav::MissionParams Piloted() {
  nav::MissionParams p;
  p.home_hold_s = 1.0;
  p.on_jam = nav::JamAction::kReturnHome;
  return p;  // no route: the pilot flies
}
}  // namespace

TEST_CASE("Pilot: the mode switch puts the mission in the manual state of its name", "[mission][pilot]") {
  PilotedFlight f(Piloted());
  f.Step(f.Links(ManualMode::kAltitude));
  CHECK(f.mission.state() == NavState::kAltitude);
  f.PilotTo({0, 0, 20}, ManualMode::kAltitude);  // the take-off is the pilot's
  f.Step(f.Links(ManualMode::kPosition));
  CHECK(f.mission.state() == NavState::kPosition);
  f.Step(f.Links(ManualMode::kStabilized));
  CHECK(f.mission.state() == NavState::kStabilized);
  CHECK(f.States() ==
        std::vector<NavState>{NavState::kTakeoff, NavState::kAltitude, NavState::kPosition, NavState::kStabilized});
  CHECK(f.mission.events()[1].reason == "pilot: altitude mode");
  // The mission does not steer: its target is wherever the vehicle is.
  CHECK((f.mission.output().destination_W - f.est.p_WB).norm() < 1e-9);
  CHECK(f.mission.output().height_setpoint_m == f.est.p_WB.z());
}

TEST_CASE("Pilot: the return switch with GPS good returns home over the path flown, and lands", "[mission][pilot]") {
  PilotedFlight f(Piloted());
  f.PilotTo({0, 0, 20}, ManualMode::kAltitude);
  f.PilotTo({100, 0, 20}, ManualMode::kPosition);
  f.PilotTo({100, 100, 30}, ManualMode::kPosition);
  f.Step(f.Links(ManualMode::kPosition, true, true, true));
  REQUIRE(f.mission.state() == NavState::kReturn);
  CHECK(f.mission.events().back().reason == "pilot: return switch: returning home");
  const std::size_t return_starts = f.track.size();
  f.FlyHome(ManualMode::kPosition, false);  // the switch back off, the mode still position: no take-back
  REQUIRE(f.mission.state() == NavState::kLanded);
  CHECK(f.mission.landing_reason() == msgs::LandingReason::kHome);
  // Back over the corner flown, never across the diagonal.
  // (The polyline's vertices are breadcrumbs, dropped every retrace_spacing_m: the corner
  // is within half that of one, the vertex there within the acceptance radius of the
  // track flown to it.)
  double nearest_corner = 1e9;
  for (std::size_t i = return_starts; i < f.track.size(); ++i) {
    nearest_corner = std::min(nearest_corner, (f.track[i] - Eigen::Vector2d(100, 0)).norm());
    CHECK(f.track[i].y() > f.track[i].x() - 100.0 - 3.5);
  }
  CHECK(nearest_corner <= 0.5 * f.params.retrace_spacing_m + f.params.acceptance_radius_m);
  CHECK(f.est.p_WB.head<2>().norm() < f.params.acceptance_radius_m);
}

TEST_CASE("Pilot: the switch back to auto (a scripted flight's end) returns home", "[mission][pilot]") {
  PilotedFlight f(Piloted());
  f.PilotTo({0, 0, 20}, ManualMode::kAltitude);
  f.PilotTo({50, 0, 20}, ManualMode::kAltitude);
  f.Step(f.Links(ManualMode::kAuto));
  REQUIRE(f.mission.state() == NavState::kReturn);
  CHECK(f.mission.events().back().reason == "pilot: switched to auto: returning home");
}

TEST_CASE("Pilot: the RC link alone lost for jam_confirm_s returns home, a shorter loss does not", "[mission][pilot]") {
  PilotedFlight f(Piloted());
  f.PilotTo({0, 0, 20}, ManualMode::kAltitude);
  for (int i = 0; i < 90; ++i) f.Step(f.Links(ManualMode::kAltitude, false));  // 1.8 s
  CHECK(f.mission.state() == NavState::kAltitude);
  f.Step(f.Links(ManualMode::kAltitude));
  for (int i = 0; i < 101; ++i) f.Step(f.Links(ManualMode::kAltitude, false));  // 2.02 s
  CHECK(f.mission.state() == NavState::kReturn);
  CHECK(f.mission.events().back().reason == "RC lost while the pilot flew: returning home");
  CHECK_FALSE(f.mission.jammed());  // the GPS was good: not the jammer
}

TEST_CASE("Pilot: the jammer (GPS and RC gone) hands over to on_jam, the sticks never take it back",
          "[mission][pilot]") {
  PilotedFlight f(Piloted());
  f.PilotTo({0, 0, 20}, ManualMode::kAltitude);
  f.PilotTo({60, 40, 20}, ManualMode::kAltitude);
  for (int i = 0; i < 101; ++i) f.Step(f.Links(ManualMode::kAltitude, false, false));
  REQUIRE(f.mission.state() == NavState::kReturn);
  CHECK(f.mission.jammed());
  CHECK(f.mission.events().back().reason.find("jammed: GPS and RC lost, returning home") == 0);
  // Out of the jammer's reach the RC comes back, its switch still on altitude.
  for (int i = 0; i < 50; ++i) f.Step(f.Links(ManualMode::kAltitude));
  CHECK(f.mission.state() == NavState::kReturn);
}

TEST_CASE("A planned route's return switch returns over the waypoints passed", "[mission][pilot]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.home_hold_s = 1.0;
  p.route = {{Eigen::Vector3d(80, 0, 10), 0.0}, {Eigen::Vector3d(80, 80, 10), 0.0}};
  PilotedFlight f(p);
  for (int i = 0; i < 100000 && f.est.p_WB.y() < 40.0; ++i) f.Step(f.Links(ManualMode::kAuto));
  REQUIRE(f.mission.state() == NavState::kOutbound);
  f.Step(f.Links(ManualMode::kAuto, true, true, true));
  REQUIRE(f.mission.state() == NavState::kReturn);
  f.FlyHome(ManualMode::kAuto, true);
  REQUIRE(f.mission.state() == NavState::kLanded);
  bool at_corner = false;
  for (const auto& q : f.track) at_corner = at_corner || (q - Eigen::Vector2d(80, 0)).norm() < 1.0;
  CHECK(at_corner);
}

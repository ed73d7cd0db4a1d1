#include "nav/mission/mission.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <utility>

using namespace boomerang;
using msgs::NavState;

namespace {
constexpr double kDt = 0.02;
constexpr msgs::TimeNs kDtNs = 20'000'000;

// Moves a perfect "vehicle" to wherever the mission points, at a fixed speed. Its
// height estimate reads height_bias_m high, so the ground is at that estimated height.
struct FakeVehicle {
  msgs::NavEstimate est;
  double height_bias_m = 0.0;
  void Follow(const nav::MissionOutput& out, double speed) {
    Eigen::Vector3d target(out.destination_W.x(), out.destination_W.y(), out.height_setpoint_m);
    Eigen::Vector3d d = target - est.p_WB;
    const double step = speed * kDt;
    if (d.norm() > step) d *= step / d.norm();
    const Eigen::Vector3d before = est.p_WB;
    est.p_WB += d;
    est.p_WB.z() = std::max(est.p_WB.z(), height_bias_m);  // the ground
    est.v_WB = (est.p_WB - before) / kDt;
  }
  // Standing on the ground with the setpoint below, the height loop gives up thrust.
  bool on_ground() const { return est.p_WB.z() <= height_bias_m; }
  nav::LinkState Links(bool gps = true, bool rc = true) const { return {gps, rc, on_ground(), false}; }
};
}  // namespace

TEST_CASE("Mission flies take-off, route, return and landing in order", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(50, 0, 20), 1.0}, {Eigen::Vector3d(50, 50, 20), 0.0}};
  p.end_action = nav::EndAction::kReturnAndLand;
  nav::Mission m(p);
  FakeVehicle v;
  m.Start(0);
  REQUIRE(m.state() == NavState::kTakeoff);
  msgs::TimeNs t = 0;
  for (int i = 0; i < 20000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    v.Follow(m.Update(v.est, v.Links(), t, kDt), 5.0);
  }
  REQUIRE(m.state() == NavState::kLanded);
  CHECK_FALSE(m.output().motors_enabled);
  std::vector<NavState> seen;
  for (const auto& e : m.events()) seen.push_back(e.to);
  CHECK(seen == std::vector<NavState>{NavState::kTakeoff, NavState::kOutbound, NavState::kReturn, NavState::kDescend,
                                      NavState::kLanded});
  CHECK(v.est.p_WB.head<2>().norm() < p.acceptance_radius_m);
}

TEST_CASE("Height setpoint ramps at the climb speed", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.climb_speed_mps = 2;
  nav::Mission m(p);
  m.Start(0);
  msgs::NavEstimate est;
  m.Update(est, {true, true}, kDtNs, 1.0);
  CHECK(m.output().height_setpoint_m == Approx(2.0));
  m.Update(est, {true, true}, 2 * kDtNs, 10.0);
  CHECK(m.output().height_setpoint_m == Approx(10.0));
}

namespace {
// Flies a mission with no route (take off, land) and returns the fastest descent of the
// height setpoint, m/s, above 10 m and below 4 m.
std::pair<double, double> DescentRates(const nav::MissionParams& p) {
  nav::Mission m(p);
  m.Start(0);
  FakeVehicle v;  // follows the setpoint closely, so its height is the ramp's
  msgs::TimeNs t = 0;
  double high = 0.0, low = 0.0;
  for (int i = 0; i < 20000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    const double before = m.output().height_setpoint_m;
    const nav::MissionOutput& out = m.Update(v.est, v.Links(), t, kDt);
    if (out.state == NavState::kDescend) {
      const double rate = (before - out.height_setpoint_m) / kDt;
      if (v.est.p_WB.z() > 10.0) high = std::max(high, rate);
      if (v.est.p_WB.z() < 4.0 && out.height_setpoint_m > 0.0) low = std::max(low, rate);
    }
    v.Follow(out, 10.0);
  }
  REQUIRE(m.state() == NavState::kLanded);
  return {high, low};
}
}  // namespace

TEST_CASE("The landing ramp slows to land_speed_mps below land_slow_height_m", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 20;
  p.descent_speed_mps = 2;
  p.land_slow_height_m = 5;
  p.land_speed_mps = 0.5;
  const auto [high, low] = DescentRates(p);
  CHECK(high == Approx(2.0));
  CHECK(low == Approx(0.5));

  p.land_slow_height_m = 0;  // off: the full descent speed to the ground
  CHECK(DescentRates(p).second == Approx(2.0));

  p.land_slow_height_m = 5;  // a land speed above the descent speed never speeds it up
  p.land_speed_mps = 5.0;
  CHECK(DescentRates(p).second == Approx(2.0));
}

TEST_CASE("Touchdown needs low thrust, and a barometer that reads high on the ground still lands", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.home_hold_s = 0;
  // Height estimate 0.8 m high: on the ground it never gets below touchdown_height_m,
  // so only the setpoint sinking below it (the ground holding the vehicle up) tells.
  for (double bias : {0.0, 0.8}) {
    nav::Mission m(p);
    m.Start(0);
    FakeVehicle v;
    v.height_bias_m = bias;
    msgs::TimeNs t = 0, ground_t = -1;
    for (int i = 0; i < 20000 && m.state() != NavState::kLanded; ++i) {
      t += kDtNs;
      v.Follow(m.Update(v.est, v.Links(), t, kDt), 10.0);
      if (m.state() == NavState::kDescend && v.on_ground() && ground_t < 0) ground_t = t;
    }
    INFO("height bias " << bias);
    REQUIRE(m.state() == NavState::kLanded);
    REQUIRE(ground_t > 0);
    // The detector's 0.5 s, and the setpoint's 1 m sink below the estimate at 1 m/s.
    CHECK(msgs::ToSeconds(t - ground_t) < 3.0);
  }

  // In the air at the ground estimate but with thrust to fly: not landed.
  nav::Mission m(p);
  m.Start(0);
  FakeVehicle v;
  msgs::TimeNs t = 0;
  for (int i = 0; i < 5000; ++i) {
    t += kDtNs;
    v.Follow(m.Update(v.est, {true, true, false, false}, t, kDt), 10.0);
  }
  CHECK(m.state() == NavState::kDescend);
  CHECK(m.output().motors_enabled);
}

TEST_CASE("On ground contact the thrust cap falls to zero, so a slow height loop still lands", "[mission]") {
  constexpr double kNoCap = std::numeric_limits<double>::infinity();
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.home_hold_s = 0;
  p.land.touchdown_thrust_ramp_s = 1.0;
  nav::Mission m(p);
  m.Start(0);
  FakeVehicle v;
  msgs::TimeNs t = 0, contact_t = -1;
  double cap_half_s = -1.0;  // time from contact until the cap fell below half the hover thrust
  bool capped_in_air = false;
  double maybe_landed_s = -1.0;  // time from contact until the mission first said maybe landed
  bool maybe_landed_in_air = false;
  for (int i = 0; i < 20000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    // A height loop that never gives up thrust on its own: the motors give the cap or
    // the hover thrust, whichever is less.
    const bool low_thrust = std::min(1.0, m.output().max_thrust_ratio) < 0.5;
    const nav::MissionOutput& out = m.Update(v.est, {true, true, low_thrust, false}, t, kDt);
    if (out.max_thrust_ratio != kNoCap && !v.on_ground()) capped_in_air = true;
    if (out.max_thrust_ratio != kNoCap && contact_t < 0) contact_t = t;
    if (out.maybe_landed && !v.on_ground()) maybe_landed_in_air = true;
    if (out.maybe_landed && maybe_landed_s < 0) maybe_landed_s = msgs::ToSeconds(t - contact_t);
    if (out.max_thrust_ratio < 0.5 && cap_half_s < 0) cap_half_s = msgs::ToSeconds(t - contact_t);
    v.Follow(out, 10.0);
  }
  REQUIRE(m.state() == NavState::kLanded);
  CHECK_FALSE(capped_in_air);
  CHECK_FALSE(maybe_landed_in_air);
  REQUIRE(contact_t > 0);
  CHECK(cap_half_s == Approx(0.5).margin(kDt + 1e-9));
  // Maybe landed once the thrust is low: the step after the cap fell below half.
  CHECK(maybe_landed_s == Approx(0.5 + kDt).margin(kDt + 1e-9));
  // Half the ramp to low thrust, then the detector's 0.5 s.
  CHECK(msgs::ToSeconds(t - contact_t) == Approx(1.0).margin(2 * kDt + 1e-9));
  CHECK(m.output().max_thrust_ratio == kNoCap);
  CHECK_FALSE(m.output().maybe_landed);
  CHECK_FALSE(m.output().motors_enabled);

  // In the air, the descent that a cut of thrust starts ends the contact: the cap goes.
  nav::Mission air(p);
  air.Start(0);
  FakeVehicle w;
  t = 0;
  for (int i = 0; i < 20000 && air.output().max_thrust_ratio == kNoCap; ++i) {
    t += kDtNs;
    w.Follow(air.Update(w.est, {true, true, false, false}, t, kDt), 10.0);
  }
  REQUIRE(air.output().max_thrust_ratio <= 1.0);
  CHECK_FALSE(air.output().maybe_landed);              // the thrust is not low: nothing says ground yet
  w.est.v_WB.z() = -2.0 * p.land.touchdown_speed_mps;  // falling
  air.Update(w.est, {true, true, false, false}, t + kDtNs, kDt);
  CHECK(air.output().max_thrust_ratio == kNoCap);
  CHECK(air.state() == NavState::kDescend);
}

TEST_CASE("Jamming is confirmed only after both links are lost for jam_confirm_s", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(500, 0, 10), 0.0}};
  p.on_jam = nav::JamAction::kHold;
  p.jam_confirm_s = 2.0;
  p.jam_hold_s = 5.0;
  nav::Mission m(p);
  FakeVehicle v;
  m.Start(0);
  msgs::TimeNs t = 0;
  auto run = [&](double seconds, nav::LinkState link) {
    for (int i = 0; i < static_cast<int>(seconds / kDt); ++i) {
      t += kDtNs;
      v.Follow(m.Update(v.est, link, t, kDt), 5.0);
    }
  };
  run(10.0, {true, true});
  REQUIRE(m.state() == NavState::kOutbound);
  run(1.0, {false, true});  // GPS alone lost: not jamming
  run(1.0, {false, false});
  CHECK(m.state() == NavState::kOutbound);
  run(1.1, {false, false});
  REQUIRE(m.state() == NavState::kHold);
  CHECK(m.jammed());
  const Eigen::Vector2d hold = m.output().destination_W.head<2>();
  CHECK((hold - v.est.p_WB.head<2>()).norm() < 1.0);
  run(5.1, {false, false});
  CHECK(m.state() == NavState::kDescend);
  CHECK(m.events().back().reason.find("hold time over") != std::string::npos);
}

TEST_CASE("Jam action return-home turns back to the take-off point", "[mission]") {
  nav::MissionParams p;
  p.route = {{Eigen::Vector3d(500, 0, 30), 0.0}};
  p.on_jam = nav::JamAction::kReturnHome;
  nav::Mission m(p);
  msgs::NavEstimate est;
  est.p_WB = Eigen::Vector3d(200, 0, 30);
  m.Start(0);
  m.Update(est, {true, true}, kDtNs, kDt);
  msgs::TimeNs t = kDtNs;
  for (int i = 0; i < 200; ++i) m.Update(est, {false, false}, t += kDtNs, kDt);
  REQUIRE(m.state() == NavState::kReturn);
  CHECK(m.output().destination_W.head<2>().norm() == 0.0);
}

namespace {
// Flies the mission with a perfect vehicle; the links drop once it is past `jam_x`.
// Returns the horizontal positions visited (every step).
std::vector<Eigen::Vector2d> FlyJammed(nav::Mission& m, double jam_x, bool spoofed_instead = false) {
  FakeVehicle v;
  m.Start(0);
  msgs::TimeNs t = 0;
  std::vector<Eigen::Vector2d> track;
  for (int i = 0; i < 40000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    const bool past = v.est.p_WB.x() > jam_x || v.est.p_WB.y() > 60.0;
    nav::LinkState link{!past || spoofed_instead, !past || spoofed_instead, v.on_ground(), past && spoofed_instead};
    v.Follow(m.Update(v.est, link, t, kDt), 5.0);
    track.push_back(v.est.p_WB.head<2>());
  }
  return track;
}
}  // namespace

TEST_CASE("Jammed on the way out, the return retraces the waypoints passed", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(100, 0, 10), 0.0}, {Eigen::Vector3d(100, 100, 10), 0.0}};
  p.on_jam = nav::JamAction::kReturnHome;
  p.return_route = nav::ReturnRoute::kRetrace;
  p.home_hold_s = 2.0;
  nav::Mission m(p);
  const auto track = FlyJammed(m, 1e9);  // jammed once north of y = 60
  REQUIRE(m.state() == NavState::kLanded);
  // Retracing: back through (100, 0), never across the diagonal to home.
  bool at_corner = false;
  for (const auto& q : track) at_corner = at_corner || (q - Eigen::Vector2d(100, 0)).norm() < 1.0;
  CHECK(at_corner);
  for (std::size_t i = track.size() / 2; i < track.size(); ++i) CHECK(track[i].x() > -1.0);
  CHECK(track.back().norm() < p.acceptance_radius_m);
  CHECK(m.events()[2].reason.find("over the outbound route") != std::string::npos);
}

TEST_CASE("The direct return flies straight home", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(100, 0, 10), 0.0}, {Eigen::Vector3d(100, 100, 10), 0.0}};
  p.on_jam = nav::JamAction::kReturnHome;
  p.return_route = nav::ReturnRoute::kDirect;
  nav::Mission m(p);
  const auto track = FlyJammed(m, 1e9);
  REQUIRE(m.state() == NavState::kLanded);
  bool at_corner_again = false;
  bool past_corner = false;
  for (const auto& q : track) {
    past_corner = past_corner || q.y() > 60.0;
    if (past_corner) at_corner_again = at_corner_again || (q - Eigen::Vector2d(100, 0)).norm() < 5.0;
  }
  CHECK_FALSE(at_corner_again);
  CHECK(track.back().norm() < p.acceptance_radius_m);
}

TEST_CASE("Home is held for home_hold_s before the descent", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(30, 0, 10), 0.0}};
  p.end_action = nav::EndAction::kReturnAndLand;
  p.home_hold_s = 4.0;
  nav::Mission m(p);
  FakeVehicle v;
  m.Start(0);
  msgs::TimeNs t = 0, return_t = -1, descend_t = -1;
  for (int i = 0; i < 20000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    v.Follow(m.Update(v.est, v.Links(), t, kDt), 5.0);
    if (return_t < 0 && m.state() == NavState::kReturn) return_t = t;
    if (descend_t < 0 && m.state() == NavState::kDescend) descend_t = t;
  }
  REQUIRE(descend_t > 0);
  // 30 m back at 5 m/s is 6 s; then the 4 s hold.
  CHECK(msgs::ToSeconds(descend_t - return_t) >= 6.0 + 4.0 - 0.5);
}

TEST_CASE("A spoofed GPS counts as jamming at once", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  p.route = {{Eigen::Vector3d(100, 0, 10), 0.0}, {Eigen::Vector3d(100, 100, 10), 0.0}};
  p.on_jam = nav::JamAction::kReturnHome;
  p.jam_confirm_s = 2.0;
  nav::Mission m(p);
  FlyJammed(m, 1e9, true);
  REQUIRE(m.events().size() >= 3);
  CHECK(m.events()[2].to == NavState::kReturn);
  CHECK(m.events()[2].reason.find("GPS spoofed") != std::string::npos);
  CHECK(m.state() == NavState::kLanded);
}

TEST_CASE("A failsafe's short landing: lands where the vehicle is, with its reason", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 30;
  p.route = {{Eigen::Vector3d(200, 0, 30), 0.0}};
  p.end_action = nav::EndAction::kReturnAndLand;
  nav::Mission m(p);
  FakeVehicle v;
  m.Start(0);
  msgs::TimeNs t = 0;
  bool limited = false, landed_short = false;
  Eigen::Vector2d decided_at = Eigen::Vector2d::Zero();
  for (int i = 0; i < 40000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    v.Follow(m.Update(v.est, v.Links(), t, kDt), 5.0);
    if (m.state() == NavState::kOutbound && v.est.p_WB.x() > 50.0 && !limited) {
      m.LimitHeight(20.0);  // the headway guard's descent: every height capped from now on
      m.Note(t, "wind: descending");
      limited = true;
      CHECK(m.output().destination_W.z() == 20.0);
      CHECK(m.state() == NavState::kOutbound);
    }
    if (limited && !landed_short && v.est.p_WB.x() > 120.0) {
      CHECK(m.landing_reason() == msgs::LandingReason::kNone);
      decided_at = v.est.p_WB.head<2>();
      m.LandShort(v.est, t, "wind: landing short", msgs::LandingReason::kWind);
      landed_short = true;
      CHECK(m.state() == NavState::kDescend);
    }
  }
  REQUIRE(m.state() == NavState::kLanded);
  CHECK(m.landing_reason() == msgs::LandingReason::kWind);
  CHECK((v.est.p_WB.head<2>() - decided_at).norm() < 0.5);  // in place, not home
  CHECK(decided_at.x() > 120.0);
  // The note keeps the mode.
  const auto note = std::find_if(m.events().begin(), m.events().end(),
                                 [](const msgs::MissionEvent& e) { return e.reason == "wind: descending"; });
  REQUIRE(note != m.events().end());
  CHECK(note->from == NavState::kOutbound);
  CHECK(note->to == NavState::kOutbound);
}

TEST_CASE("A landing short for want of a position comes down fast to the slow height, others do not", "[mission]") {
  // The rate of the height ramp of a descent decided at 60 m for `why`, above and below 15 m.
  const auto rates = [](msgs::LandingReason why) {
    nav::MissionParams p;  // 2.5 m/s down to 15 m for lost and wind; descent 1 m/s
    p.takeoff_height_m = 60;
    p.route = {{Eigen::Vector3d(500, 0, 60), 0.0}};
    nav::Mission m(p);
    FakeVehicle v;
    m.Start(0);
    msgs::TimeNs t = 0;
    double high = 0.0, low = 0.0;
    for (int i = 0; i < 60000 && m.state() != NavState::kLanded; ++i) {
      t += kDtNs;
      if (m.state() == NavState::kOutbound && v.est.p_WB.x() > 50.0) m.LandShort(v.est, t, "short", why);
      const double before = m.output().height_setpoint_m;
      const nav::MissionOutput& out = m.Update(v.est, v.Links(), t, kDt);
      if (out.state == NavState::kDescend) {
        const double rate = (before - out.height_setpoint_m) / kDt;
        if (v.est.p_WB.z() > 20.0) high = std::max(high, rate);
        if (v.est.p_WB.z() < 12.0 && out.height_setpoint_m > 0.0) low = std::max(low, rate);
      }
      v.Follow(out, 10.0);
    }
    REQUIRE(m.state() == NavState::kLanded);
    return std::make_pair(high, low);
  };
  for (msgs::LandingReason why : {msgs::LandingReason::kLost, msgs::LandingReason::kWind}) {
    const auto [high, low] = rates(why);
    CHECK(high == Approx(2.5));
    CHECK(low == Approx(1.0));
  }
  for (msgs::LandingReason why : {msgs::LandingReason::kSensor, msgs::LandingReason::kMotor}) {
    CHECK(rates(why).first == Approx(1.0));  // a failing sensor or motor: the gentle descent
  }
}

TEST_CASE("Each landing says why it lands there", "[mission]") {
  const auto reason_of = [](nav::MissionParams p) {
    nav::Mission m(p);
    FakeVehicle v;
    m.Start(0);
    msgs::TimeNs t = 0;
    for (int i = 0; i < 40000 && m.state() != NavState::kLanded; ++i) {
      t += kDtNs;
      v.Follow(m.Update(v.est, v.Links(), t, kDt), 5.0);
    }
    return m.landing_reason();
  };
  nav::MissionParams p;
  p.takeoff_height_m = 10;
  CHECK(reason_of(p) == msgs::LandingReason::kNoRoute);
  p.route = {{Eigen::Vector3d(30, 0, 10), 0.0}};
  CHECK(reason_of(p) == msgs::LandingReason::kRouteEnd);
  p.end_action = nav::EndAction::kReturnAndLand;
  CHECK(reason_of(p) == msgs::LandingReason::kHome);
  p.max_mission_s = 5.0;
  CHECK(reason_of(p) == msgs::LandingReason::kTimeLimit);
}

TEST_CASE("A failsafe's climb raises every height until it ends", "[mission]") {
  nav::MissionParams p;
  p.takeoff_height_m = 30;
  p.route = {{Eigen::Vector3d(100, 0, 30), 0.0}, {Eigen::Vector3d(100, 100, 30), 0.0}};
  nav::Mission m(p);
  FakeVehicle v;
  m.Start(0);
  msgs::TimeNs t = 0;
  bool climbed = false, ended = false;
  for (int i = 0; i < 40000 && m.state() != NavState::kLanded; ++i) {
    t += kDtNs;
    v.Follow(m.Update(v.est, v.Links(), t, kDt), 5.0);
    if (!climbed && m.state() == NavState::kOutbound) {
      m.ClimbBy(20.0);
      climbed = true;
      CHECK(m.output().destination_W.z() == 50.0);
    }
    if (climbed && !ended && m.waypoint_index() == 1) {
      CHECK(m.output().destination_W.z() == 50.0);  // the next waypoint's height, raised
      m.ClimbBy(0.0);
      ended = true;
      CHECK(m.output().destination_W.z() == 30.0);
    }
  }
  CHECK(ended);
  CHECK(m.state() == NavState::kLanded);
}

#include "nav/control/ptp_autopilot.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "nav/control/attitude.h"
#include "nav/control/gain_profile.h"
#include "nav/control/stabiliser.h"
#include "tests/nav/control/point_mass.h"
#include "tests/nav/control/quad_model.h"

using namespace boomerang;
using namespace boomerang::nav;
using Catch::Matchers::WithinAbs;

using test::At;
using test::kG;
using test::PointMass;
using test::TiltToAccel;

namespace {

struct Flight {
  double overshoot_m = 0.0;
  double within_1m_after_s = 0.0;  // last time farther than 1 m
  double final_error_m = 0.0;
  double max_cross_track_m = 0.0;
};

Flight FlyPointMass(const PtpAutopilotParams& params, const Eigen::Vector2d& goal, double seconds, double yaw = 0.0) {
  PtpAutopilotParams p = params;
  p.yaw_rad = yaw;
  PtpAutopilot ap(p);
  PointMass m;
  m.yaw = yaw;
  ap.SetDestination(Eigen::Vector3d(goal.x(), goal.y(), 10.0));
  const int period = static_cast<int>(std::lround(1000.0 / p.rate_hz));
  const Eigen::Vector2d dir = goal.normalized();
  msgs::AttitudeHeightCommand cmd;
  Flight f;
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
    if (k % period == 0) cmd = ap.Update(m.Estimate(), k * 1'000'000LL);
    m.Step(cmd, 1e-3);
    const double along = m.p.dot(dir);
    const double cross = std::abs(dir.x() * m.p.y() - dir.y() * m.p.x());
    f.overshoot_m = std::max(f.overshoot_m, along - goal.norm());
    f.max_cross_track_m = std::max(f.max_cross_track_m, cross);
    if ((m.p - goal).norm() > 1.0) f.within_1m_after_s = k * 1e-3;
  }
  f.final_error_m = (m.p - goal).norm();
  return f;
}

}  // namespace

TEST_CASE("AccelToTilt is exact for level flight at any heading", "[ptp]") {
  for (double yaw : {0.0, 0.7, std::numbers::pi / 2.0, -2.5}) {
    for (const Eigen::Vector2d& a :
         {Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(-1.0, 3.0), Eigen::Vector2d(0.5, -4.0)}) {
      double roll = 0.0, pitch = 0.0;
      AccelToTilt(a, yaw, &roll, &pitch);
      const Eigen::Vector2d back = TiltToAccel(roll, pitch, yaw);
      REQUIRE_THAT(back.x(), WithinAbs(a.x(), 1e-12));
      REQUIRE_THAT(back.y(), WithinAbs(a.y(), 1e-12));
    }
  }
}

TEST_CASE("PtP signs: east and north at yaw 0 and at yaw 90 deg", "[ptp]") {
  const PtpAutopilotParams p = TunedGains().autopilot;
  auto command = [&](const Eigen::Vector3d& goal, double yaw) {
    PtpAutopilot ap(p);
    ap.SetDestination(goal);
    return ap.Update(At(Eigen::Vector3d::Zero(), yaw), 0);
  };
  // Facing east: east is ahead (pitch nose down > 0), north is to the left (roll < 0 tilts
  // the thrust toward +y_B = left).
  msgs::AttitudeHeightCommand c = command({20, 0, 5}, 0.0);
  REQUIRE(c.pitch > 0.0);
  REQUIRE_THAT(c.roll, WithinAbs(0.0, 1e-12));
  REQUIRE(c.height_m == 5.0);
  c = command({0, 20, 5}, 0.0);
  REQUIRE(c.roll < 0.0);
  REQUIRE_THAT(c.pitch, WithinAbs(0.0, 1e-12));
  // Facing north: north is ahead, east is to the right (roll > 0).
  const double north = std::numbers::pi / 2.0;
  c = command({0, 20, 5}, north);
  REQUIRE(c.pitch > 0.0);
  REQUIRE_THAT(c.roll, WithinAbs(0.0, 1e-12));
  c = command({20, 0, 5}, north);
  REQUIRE(c.roll > 0.0);
  REQUIRE_THAT(c.pitch, WithinAbs(0.0, 1e-12));
  // Behind: nose up.
  c = command({-20, 0, 5}, 0.0);
  REQUIRE(c.pitch < 0.0);
}

TEST_CASE("PtP caps tilt and speed", "[ptp]") {
  const PtpAutopilotParams p = TunedGains().autopilot;
  PtpAutopilot ap(p);
  ap.SetDestination({1000, 1000, 0});
  msgs::NavEstimate e = At(Eigen::Vector3d::Zero());
  const msgs::AttitudeHeightCommand c = ap.Update(e, 0);
  REQUIRE_THAT(ap.accel_command().norm(), WithinAbs(kG * std::tan(p.max_tilt_rad), 1e-9));
  const Eigen::Vector3d z = FromEulerZyx({c.roll, c.pitch, c.yaw}) * Eigen::Vector3d::UnitZ();
  REQUIRE_THAT(std::acos(z.z()), WithinAbs(p.max_tilt_rad, 1e-9));
  // Already at the speed limit toward the goal: the speed loop asks for no more.
  PtpAutopilot ap2(p);
  ap2.SetDestination({1000, 0, 0});
  e.v_WB.x() = p.max_speed_mps;
  ap2.Update(e, 0);
  REQUIRE_THAT(ap2.accel_command().x(), WithinAbs(0.0, 1e-12));
}

TEST_CASE("SetDestination resets all PIDs only when the destination changes", "[ptp]") {
  for (const GainProfile& g : {PaperGains(), TunedGains()}) {
    INFO(g.name);
    const msgs::NavEstimate e = At({3.0, -2.0, 0.0});
    auto warm = [&](PtpAutopilot& ap) {
      ap.SetDestination({50, 40, 10});
      for (int i = 0; i < 40; ++i) ap.Update(At({0.1 * i, 0.05 * i, 0.0}), 0);
    };
    PtpAutopilot fresh(g.autopilot);
    fresh.SetDestination({-30, 10, 10});
    const msgs::AttitudeHeightCommand want = fresh.Update(e, 0);

    PtpAutopilot changed(g.autopilot);
    warm(changed);
    changed.SetDestination({-30, 10, 10});
    const msgs::AttitudeHeightCommand got = changed.Update(e, 0);
    REQUIRE(got.roll == want.roll);
    REQUIRE(got.pitch == want.pitch);

    // The same destination again keeps the integrators and derivative memory.
    PtpAutopilot same(g.autopilot);
    warm(same);
    same.SetDestination({50, 40, 10});
    PtpAutopilot reference(g.autopilot);
    warm(reference);
    const msgs::AttitudeHeightCommand a = same.Update(e, 0);
    const msgs::AttitudeHeightCommand b = reference.Update(e, 0);
    REQUIRE(a.roll == b.roll);
    REQUIRE(a.pitch == b.pitch);
    PtpAutopilot reset(g.autopilot);
    reset.SetDestination({50, 40, 10});
    const msgs::AttitudeHeightCommand c = reset.Update(e, 0);
    REQUIRE((a.roll != c.roll || a.pitch != c.pitch));
  }
}

TEST_CASE("PtP without a usable position flies level at the destination height", "[ptp]") {
  PtpAutopilot ap(TunedGains().autopilot);
  msgs::NavEstimate e = At({1, 2, 3});
  msgs::AttitudeHeightCommand c = ap.Update(e, 7);
  REQUIRE(c.t_sample == 7);
  REQUIRE(c.roll == 0.0);
  REQUIRE(c.pitch == 0.0);
  REQUIRE(c.height_m == 3.0);  // no destination: hold the current height
  ap.SetDestination({100, 0, 25});
  e.position_valid = false;
  c = ap.Update(e, 8);
  REQUIRE(c.roll == 0.0);
  REQUIRE(c.pitch == 0.0);
  REQUIRE(c.height_m == 25.0);
}

TEST_CASE("Tuned PtP on a point mass: 100 m steps within 1 m, overshoot <= 5 %", "[ptp][closed_loop]") {
  const PtpAutopilotParams p = TunedGains().autopilot;
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(100, 0), Eigen::Vector2d(0, 100), Eigen::Vector2d(-60, 80)}) {
    for (double yaw : {0.0, std::numbers::pi / 2.0}) {
      const Flight f = FlyPointMass(p, goal, 60.0, yaw);
      INFO("goal " << goal.transpose() << " yaw " << yaw << ": overshoot " << f.overshoot_m << " m, within 1 m after "
                   << f.within_1m_after_s << " s, final " << f.final_error_m << " m");
      REQUIRE(f.overshoot_m <= 5.0);
      REQUIRE(f.within_1m_after_s < 25.0);  // measured about 16 s
      REQUIRE(f.final_error_m < 0.2);
      REQUIRE(f.max_cross_track_m < 0.01);
    }
  }
}

TEST_CASE("Paper PtP and stabiliser on the rigid-body model reach a 100 m step", "[ptp][closed_loop]") {
  // What Tables 1 and 2 do together under our reading: slow but stable.
  const GainProfile g = PaperGains();
  Stabiliser stab(g.stabiliser);
  PtpAutopilot ap(g.autopilot);
  test::QuadModel model;
  ap.SetDestination({100, 0, 0});
  const int sp = static_cast<int>(std::lround(1000.0 / g.stabiliser.rate_hz));
  const int pp = static_cast<int>(std::lround(1000.0 / g.autopilot.rate_hz));
  msgs::AttitudeHeightCommand cmd;
  msgs::MotorCommand motors;
  motors.power.fill(g.stabiliser.hover_power);
  double overshoot = 0.0, within = 0.0, max_height_error = 0.0;
  for (int k = 0; k < 80'000; ++k) {
    if (k % pp == 0) cmd = ap.Update(model.Estimate(), k * 1'000'000LL);
    if (k % sp == 0) motors = stab.Update(model.Estimate(), cmd, k * 1'000'000LL);
    model.Step(motors, 1e-3);
    overshoot = std::max(overshoot, model.p_W_.x() - 100.0);
    max_height_error = std::max(max_height_error, std::abs(model.p_W_.z()));
    if ((model.p_W_ - Eigen::Vector3d(100, 0, 0)).norm() > 1.0) within = k * 1e-3;
  }
  INFO("overshoot " << overshoot << " m, within 1 m after " << within << " s, height error " << max_height_error);
  REQUIRE(overshoot < 5.0);  // measured 0.9 m
  REQUIRE(within < 50.0);    // measured 36 s
  REQUIRE(max_height_error < 1.0);
}

TEST_CASE("PtP's raised tilt allowance: more tilt, and the wind's trim no longer capped", "[ptp]") {
  // Held 3 m east of the target at rest (a wind it cannot see): the position loop asks
  // 0.6 x 3 = 1.8 m/s west, the speed loop 2 x 1.8 = 3.6 m/s^2 plus its integral.
  const auto west_command_after_30s = [](PtpAutopilot& a) {
    a.SetDestination({0, 0, 5});
    const msgs::NavEstimate e = At(Eigen::Vector3d(3.0, 0.0, 5.0));
    for (int i = 0; i < 3000; ++i) a.Update(e, static_cast<msgs::TimeNs>(i) * 10'000'000);
    return -a.accel_command().x();
  };
  // A route allowed 30 deg from the start keeps the profile's 1.5 m/s^2 cap on the trim:
  // 3.6 + 1.5, short of the 30 deg authority (5.66 m/s^2).
  PtpAutopilotParams p = TunedGains().autopilot;
  p.max_tilt_rad = 30.0 * kRadPerDeg;
  PtpAutopilot planned(p);
  CHECK(west_command_after_30s(planned) == Approx(3.6 + 1.5).epsilon(1e-6));
  // Raised to 30 deg by the headway guard from the route's 15: the trim may take it all.
  p.max_tilt_rad = 15.0 * kRadPerDeg;
  PtpAutopilot raised(p);
  raised.SetMaxTilt(30.0 * kRadPerDeg);
  CHECK(raised.max_tilt_rad() == Approx(30.0 * kRadPerDeg));
  CHECK(west_command_after_30s(raised) == Approx(kG * std::tan(30.0 * kRadPerDeg)).epsilon(1e-9));
  // At the route's allowance: capped by the tilt (15 deg: 2.63 m/s^2).
  PtpAutopilot route(p);
  CHECK(west_command_after_30s(route) == Approx(kG * std::tan(15.0 * kRadPerDeg)).epsilon(1e-9));
}

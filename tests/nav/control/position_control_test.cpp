#include "nav/control/position_control.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "nav/control/gain_profile.h"
#include "tests/nav/control/point_mass.h"

using namespace boomerang;
using namespace boomerang::nav;
using msgs::ManualMode;

namespace {

msgs::RcFrame Sticks(double roll, double pitch, double yaw = 0.0, double throttle = 0.0) {
  msgs::RcFrame rc;
  rc.link_ok = true;
  rc.mode = ManualMode::kPosition;
  rc.roll = roll;
  rc.pitch = pitch;
  rc.yaw = yaw;
  rc.throttle = throttle;
  return rc;
}

// Flies the point mass on the position mode for `seconds` of the sticks, at the tuned
// autopilot's rate; returns the last command.
struct PositionFlight {
  explicit PositionFlight(double yaw) : control(ManualControlParams{}, TunedGains().autopilot) {
    mass.yaw = yaw;
    control.Reset(mass.Estimate());
  }
  msgs::AttitudeHeightCommand Fly(const msgs::RcFrame& rc, double seconds) {
    const int period = static_cast<int>(std::lround(1000.0 / TunedGains().autopilot.rate_hz));
    msgs::AttitudeHeightCommand cmd;
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k, ++tick) {
      if (k % period == 0) cmd = control.Update(rc, mass.Estimate(), tick * 1'000'000LL);
      mass.Step(cmd, 1e-3);
    }
    return cmd;
  }
  PositionControl control;
  test::PointMass mass;
  std::int64_t tick = 0;
};

}  // namespace

TEST_CASE("Position mode: full pitch flies forward and full roll right, at max_speed_mps", "[control][manual]") {
  const double v_max = ManualControlParams{}.max_speed_mps;  // 5 m/s
  struct Case {
    double yaw, roll, pitch;
    Eigen::Vector2d v;  // ENU
  };
  const double half_pi = std::numbers::pi / 2.0;
  for (const Case& c : {Case{0.0, 0.0, 1.0, {v_max, 0.0}},       // facing east, forward: east
                        Case{0.0, 1.0, 0.0, {0.0, -v_max}},      // facing east, right: south
                        Case{half_pi, 0.0, 1.0, {0.0, v_max}},   // facing north, forward: north
                        Case{half_pi, 1.0, 0.0, {v_max, 0.0}}})  // facing north, right: east
  {
    PositionFlight f(c.yaw);
    f.Fly(Sticks(c.roll, c.pitch), 15.0);
    INFO("yaw " << c.yaw << " roll " << c.roll << " pitch " << c.pitch << ": v " << f.mass.v.transpose());
    CHECK((f.mass.v - c.v).norm() < 0.1);
    CHECK_FALSE(f.control.holding());
  }
}

TEST_CASE("Position mode: released sticks brake and hold the position, against a steady push", "[control][manual]") {
  PositionFlight f(0.3);
  f.mass.disturbance = Eigen::Vector2d(0.4, -0.3);  // a wind's drag, m/s^2
  f.Fly(Sticks(0.2, 0.8), 10.0);
  REQUIRE(f.mass.v.norm() > 3.0);
  f.Fly(Sticks(0.0, 0.0), 5.0);  // braked and locked
  REQUIRE(f.control.holding());
  const Eigen::Vector2d held = f.control.hold_point().head<2>();
  // The lock comes where the vehicle was slower than hold_speed_mps; it stays near there.
  double wander = 0.0;
  for (int s = 0; s < 60; ++s) {
    f.Fly(Sticks(0.0, 0.0), 1.0);
    wander = std::max(wander, (f.mass.p - held).norm());
  }
  INFO("largest distance from the hold point in 60 s: " << wander << " m");
  CHECK(wander < 1.0);
  CHECK((f.mass.p - held).norm() < 0.1);  // the speed loops' integral has taken the push
  // A stick within the deadband is still a release.
  f.Fly(Sticks(0.03, -0.04), 5.0);
  CHECK(f.control.holding());
}

TEST_CASE("Position mode: the yaw stick turns, the throttle climbs, as in the altitude mode", "[control][manual]") {
  PositionFlight f(0.0);
  const msgs::AttitudeHeightCommand turn = f.Fly(Sticks(0.0, 0.0, 1.0, 0.0), 1.0);
  CHECK(turn.yaw == Approx(-std::numbers::pi / 2.0).margin(0.02));  // 90 deg/s clockwise
  const msgs::AttitudeHeightCommand climb = f.Fly(Sticks(0.0, 0.0, 0.0, 1.0), 0.5);
  // 3 m/s up, the set point 2 m ahead of the point mass (which holds its height) at most.
  CHECK(climb.height_m == Approx(1.5).margin(0.05));
}

#include "nav/control/manual_control.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace boomerang;
using msgs::ManualMode;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.01;  // a 100 Hz stabiliser

msgs::NavEstimate At(double height_m, double yaw_rad) {
  msgs::NavEstimate e;
  e.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  e.p_WB.z() = height_m;
  return e;
}

msgs::RcFrame Sticks(ManualMode mode, double roll, double pitch, double yaw, double throttle) {
  msgs::RcFrame rc;
  rc.link_ok = true;
  rc.mode = mode;
  rc.roll = roll;
  rc.pitch = pitch;
  rc.yaw = yaw;
  rc.throttle = throttle;
  return rc;
}
}  // namespace

TEST_CASE("Manual: full roll and pitch give the tilt limit, the centre gives level", "[fc][manual]") {
  nav::ManualControlParams p;  // 25 deg
  nav::ManualControl m(p);
  const msgs::NavEstimate est = At(10.0, 0.3);
  m.Reset(est);
  const auto full = m.Update(Sticks(ManualMode::kAltitude, 1.0, -1.0, 0.0, 0.0), est, 0, kDt);
  CHECK(full.roll == Approx(25.0 * kDeg));
  CHECK(full.pitch == Approx(-25.0 * kDeg));
  const auto rest = m.Update(Sticks(ManualMode::kAltitude, 0.03, -0.02, 0.0, 0.0), est, 0, kDt);  // in the deadband
  CHECK(rest.roll == 0.0);
  CHECK(rest.pitch == 0.0);
  CHECK(rest.yaw == Approx(0.3));  // the yaw it had at the switch
}

TEST_CASE("Manual: the yaw stick turns at the rate limit, clockwise", "[fc][manual]") {
  nav::ManualControl m({});  // 90 deg/s
  const msgs::NavEstimate est = At(10.0, 0.0);
  m.Reset(est);
  double yaw = 0.0;
  for (int i = 0; i < 100; ++i) yaw = m.Update(Sticks(ManualMode::kAltitude, 0, 0, 1.0, 0), est, 0, kDt).yaw;
  CHECK(yaw == Approx(-90.0 * kDeg));  // 1 s of full right yaw: a quarter turn clockwise
}

TEST_CASE("Manual altitude: the throttle is a climb rate, the centre holds the height", "[fc][manual]") {
  nav::ManualControlParams p;  // 3 m/s up, 1.5 m/s down, 0.1 band, 3 m lead
  nav::ManualControl m(p);
  msgs::NavEstimate est = At(20.0, 0.0);
  m.Reset(est);
  // The vehicle follows its set point exactly: the set point's rate is the climb rate.
  double sp = 20.0;
  for (int i = 0; i < 100; ++i) {
    sp = m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, 1.0), est, 0, kDt).height_m;
    est.p_WB.z() = sp;
  }
  CHECK(sp == Approx(23.0));
  for (int i = 0; i < 100; ++i) {
    sp = m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, -1.0), est, 0, kDt).height_m;
    est.p_WB.z() = sp;
  }
  CHECK(sp == Approx(21.5));
  for (int i = 0; i < 100; ++i) sp = m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, 0.08), est, 0, kDt).height_m;
  CHECK(sp == Approx(21.5));  // inside the band: holds
  CHECK(std::isnan(m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, 0), est, 0, kDt).collective_ratio));
  // A vehicle that does not climb: the set point waits 3 m ahead.
  for (int i = 0; i < 1000; ++i) sp = m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, 1.0), est, 0, kDt).height_m;
  CHECK(sp == Approx(24.5));
}

TEST_CASE("Manual stabilized: the throttle is the collective, hover at the centre", "[fc][manual]") {
  nav::ManualControlParams p;  // 0.2 .. 1 .. 1.8
  nav::ManualControl m(p);
  const msgs::NavEstimate est = At(5.0, 0.0);
  m.Reset(est);
  CHECK(m.Update(Sticks(ManualMode::kStabilized, 0, 0, 0, 0.0), est, 0, kDt).collective_ratio == Approx(1.0));
  CHECK(m.Update(Sticks(ManualMode::kStabilized, 0, 0, 0, -1.0), est, 0, kDt).collective_ratio == Approx(0.2));
  CHECK(m.Update(Sticks(ManualMode::kStabilized, 0, 0, 0, 1.0), est, 0, kDt).collective_ratio == Approx(1.8));
  CHECK(m.Update(Sticks(ManualMode::kStabilized, 0, 0, 0, 0.5), est, 0, kDt).collective_ratio == Approx(1.4));
  // Switching to altitude holds the height it has then: no jump.
  msgs::NavEstimate higher = At(7.5, 0.0);
  m.Update(Sticks(ManualMode::kStabilized, 0, 0, 0, 0.0), higher, 0, kDt);
  CHECK(m.Update(Sticks(ManualMode::kAltitude, 0, 0, 0, 0.0), higher, 0, kDt).height_m == Approx(7.5));
}

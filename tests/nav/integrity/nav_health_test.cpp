#include "nav/integrity/nav_health.h"

#include <catch2/catch.hpp>

using namespace boomerang;
using msgs::NavHealthState;

namespace {
constexpr msgs::TimeNs kStepNs = 10'000'000;  // the autopilot's 100 Hz

// A flight of `seconds` at 100 Hz whose aiding is what `aid(t_s, &in)` says; returns the
// states seen at the end and the first time each non-healthy state appeared.
struct Seen {
  NavHealthState last = NavHealthState::kHealthy;
  double first_degraded_s = -1.0, first_lost_s = -1.0;
  std::string last_reason;
  int changes = 0;
};

template <class Aid>
Seen Fly(nav::NavHealthMonitor& m, double seconds, Aid aid) {
  Seen seen;
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  for (msgs::TimeNs t = 0; t <= static_cast<msgs::TimeNs>(seconds * 1e9); t += kStepNs) {
    in.t = t;
    aid(msgs::ToSeconds(t), &in);
    seen.changes += m.Update(in) ? 1 : 0;
    const msgs::NavHealth& h = m.status();
    if (h.state == NavHealthState::kDegraded && seen.first_degraded_s < 0) seen.first_degraded_s = msgs::ToSeconds(t);
    if (h.state == NavHealthState::kLost && seen.first_lost_s < 0) seen.first_lost_s = msgs::ToSeconds(t);
    seen.last = h.state;
    seen.last_reason = h.reason;
  }
  return seen;
}
}  // namespace

TEST_CASE("Nav health: fixes every frame keep it healthy", "[integrity]") {
  nav::NavHealthMonitor m({});
  const Seen seen = Fly(m, 120.0, [](double t, nav::NavHealthInputs* in) {
    in->position_fixes = static_cast<std::int64_t>(t * 10.0);  // a map fix at 10 Hz
  });
  CHECK(seen.last == NavHealthState::kHealthy);
  CHECK(seen.first_degraded_s < 0);
  CHECK(seen.changes == 0);
}

TEST_CASE("Nav health: no position fix degrades it, no aiding at all loses it", "[integrity]") {
  nav::NavHealthParams p;  // degraded after 10 s without a fix, lost after 90 s without aiding
  nav::NavHealthMonitor m(p);
  const Seen seen = Fly(m, 200.0, [](double t, nav::NavHealthInputs* in) {
    if (t < 50.0) in->position_fixes = static_cast<std::int64_t>(t * 10.0);  // fixes stop at 50 s
  });
  // The last fix counted at 49.9 s: degraded 10 s after it, lost 90 s after it.
  CHECK(seen.first_degraded_s == Approx(59.9).margin(0.02));
  CHECK(seen.first_lost_s == Approx(139.9).margin(0.02));
  CHECK(seen.last == NavHealthState::kLost);
  CHECK_THAT(seen.last_reason, Catch::Contains("no horizontal aiding for"));

  // Odometry alone keeps it from lost (the drift grows linearly, not quadratically) but
  // not from degraded.
  nav::NavHealthMonitor odometry(p);
  const Seen with_odometry = Fly(odometry, 200.0, [](double t, nav::NavHealthInputs* in) {
    if (t < 50.0) in->position_fixes = static_cast<std::int64_t>(t * 10.0);
    in->velocity_fixes = static_cast<std::int64_t>(t * 5.0);
  });
  CHECK(with_odometry.first_degraded_s == Approx(59.9).margin(0.02));
  CHECK(with_odometry.first_lost_s < 0);
  CHECK_THAT(with_odometry.last_reason, Catch::Contains("no position fix for"));
}

TEST_CASE("Nav health: on the ground the clocks wait", "[integrity]") {
  nav::NavHealthMonitor m({});
  nav::NavHealthInputs in;
  in.horizontal_sigma_m = 1.0;
  for (msgs::TimeNs t = 0; t < 300'000'000'000; t += kStepNs) {
    in.t = t;
    in.flying = false;  // no fixes at all, but not flying: nothing to judge
    m.Update(in);
    REQUIRE(m.status().state == NavHealthState::kHealthy);
  }
}

TEST_CASE("Nav health: the filter's own sigma degrades, then loses it", "[integrity]") {
  nav::NavHealthMonitor m({});  // 5 m and 50 m
  const Seen seen = Fly(m, 100.0, [](double t, nav::NavHealthInputs* in) {
    in->position_fixes = static_cast<std::int64_t>(t * 10.0);
    in->horizontal_sigma_m = 1.0 + t;  // a filter whose fixes do not help
  });
  CHECK(seen.first_degraded_s == Approx(4.01).margin(0.011));
  CHECK(seen.first_lost_s == Approx(49.01).margin(0.011));
  CHECK_THAT(seen.last_reason, Catch::Contains("horizontal sigma"));
}

TEST_CASE("Nav health: map fixes inconsistent with the filter", "[integrity]") {
  nav::NavHealthParams p;
  nav::NavHealthMonitor consistent(p), inconsistent(p);
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  for (int i = 0; i < 40; ++i) {
    in.t = static_cast<msgs::TimeNs>(i) * 100'000'000;
    in.position_fixes = i;
    // A consistent fix's NIS averages its 2 degrees of freedom; these alternate 1 and 3.
    consistent.OnMapFixNis(i % 2 ? 1.0 : 3.0);
    inconsistent.OnMapFixNis(i % 2 ? 8.0 : 12.0);
    consistent.Update(in);
    inconsistent.Update(in);
  }
  CHECK(consistent.status().state == NavHealthState::kHealthy);
  CHECK(consistent.map_fix_nis_mean() == Approx(2.0));
  CHECK(inconsistent.status().state == NavHealthState::kDegraded);
  CHECK_THAT(inconsistent.status().reason, Catch::Contains("map fixes inconsistent"));
}

TEST_CASE("Nav health: a stuck sensor is named", "[integrity]") {
  nav::NavHealthParams p;
  p.stuck_samples = 25;
  nav::NavHealthMonitor m(p);
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  msgs::ImuSample imu;
  msgs::BaroSample baro;
  for (int i = 0; i < 100; ++i) {
    in.t = static_cast<msgs::TimeNs>(i) * 1'000'000;
    in.position_fixes = i;
    imu.specific_force_B = Eigen::Vector3d(0.01 * i, 0.0, 9.81);  // alive
    m.OnImu(imu);
    baro.pressure_pa = 99000 + (i % 3);  // alive: quantised, but it moves
    m.OnBaro(baro);
    m.Update(in);
    REQUIRE(m.status().state == NavHealthState::kHealthy);
  }
  for (int i = 0; i < 30; ++i) {
    baro.pressure_pa = 99001;  // frozen
    m.OnBaro(baro);
    imu.specific_force_B.x() += 0.01;
    m.OnImu(imu);
  }
  m.Update(in);
  CHECK(m.status().state == NavHealthState::kDegraded);
  CHECK(m.status().reason == "barometer stuck");
}

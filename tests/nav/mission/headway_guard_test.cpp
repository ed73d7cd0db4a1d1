#include "nav/mission/headway_guard.h"

#include <catch2/catch.hpp>
#include <vector>

using namespace boomerang;
using nav::HeadwayAction;

namespace {
constexpr msgs::TimeNs kStepNs = 10'000'000;  // the autopilot's 100 Hz
constexpr double kBaseTilt = 15.0 * kRadPerDeg;

// Flies the guard along a straight track toward a target 200 m east: the vehicle closes
// at `closing_mps` (negative: blown back), its height falling as `height_of(t)` says.
struct Run {
  std::vector<HeadwayAction> actions;
  std::vector<double> at_s;
  double final_tilt = 0.0;
};

template <class Height>
Run Fly(nav::HeadwayGuard& guard, double closing_mps, double seconds, Height height_of,
        double start_distance_m = 200.0) {
  Run run;
  const Eigen::Vector2d target(start_distance_m, 0.0);
  msgs::NavEstimate est;
  est.position_valid = true;
  for (msgs::TimeNs t = 0; t <= static_cast<msgs::TimeNs>(seconds * 1e9); t += kStepNs) {
    const double s = msgs::ToSeconds(t);
    est.p_WB = Eigen::Vector3d(closing_mps * s, 0.0, height_of(s));
    const nav::HeadwayAdvice& a = guard.Update(est, target, true, t);
    if (a.action != HeadwayAction::kNone) {
      run.actions.push_back(a.action);
      run.at_s.push_back(s);
    }
  }
  run.final_tilt = guard.max_tilt_rad();
  return run;
}
}  // namespace

TEST_CASE("Headway guard: a vehicle making headway is left alone", "[mission][headway]") {
  nav::HeadwayGuard guard({}, kBaseTilt);
  const Run run = Fly(guard, 3.0, 60.0, [](double) { return 110.0; });
  CHECK(run.actions.empty());
  CHECK(run.final_tilt == kBaseTilt);
}

TEST_CASE("Headway guard: blown back, it raises the tilt, descends, then lands", "[mission][headway]") {
  nav::HeadwayGuardParams p;  // 1 m/s floor, 8 s windows, 5 deg steps to 30 deg, floor 40 m
  nav::HeadwayGuard guard(p, kBaseTilt);
  // Blown back at 0.5 m/s; once told to descend, it sinks at 2 m/s to the floor.
  double descend_from = -1.0;
  const Run run = Fly(guard, -0.5, 160.0, [&](double s) {
    if (guard.descending() && descend_from < 0) descend_from = s;
    return descend_from < 0 ? 110.0 : std::max(40.0, 110.0 - 2.0 * (s - descend_from));
  });
  const std::vector<HeadwayAction> want = {HeadwayAction::kRaiseTilt, HeadwayAction::kRaiseTilt,
                                           HeadwayAction::kRaiseTilt, HeadwayAction::kDescend, HeadwayAction::kLand};
  REQUIRE(run.actions == want);
  CHECK(run.final_tilt == Approx(30.0 * kRadPerDeg));
  // One window to notice (no grace: the target was set at rest), one per step after it;
  // the landing waits for the floor (35 s down from 110 m at 2 m/s) and one window there.
  CHECK(run.at_s[0] == Approx(8.0).margin(0.05));
  CHECK(run.at_s[1] == Approx(16.0).margin(1.05));
  CHECK(run.at_s[3] == Approx(32.0).margin(3.1));
  CHECK(run.at_s[4] > run.at_s[3] + 35.0);
  CHECK(run.at_s[4] < run.at_s[3] + 35.0 + 2 * p.window_s + 1.0);
}

TEST_CASE("Headway guard: slow near the target is not lost headway", "[mission][headway]") {
  const auto level = [](double) { return 110.0; };
  // 10 m from the target and closing slowly: the autopilot is slowing down on purpose.
  nav::HeadwayGuard slowing({}, kBaseTilt);
  CHECK(Fly(slowing, 0.3, 20.0, level, 10.0).actions.empty());
  // The same speed 100 m out is lost headway.
  nav::HeadwayGuard far({}, kBaseTilt);
  CHECK_FALSE(Fly(far, 0.3, 20.0, level, 100.0).actions.empty());
}

TEST_CASE("Headway guard: turning around for a new target is not lost headway", "[mission][headway]") {
  // The return's first seconds: moving away at 10 m/s, braking at 2.6 m/s^2 (15 deg),
  // then closing at 10 m/s. Over the first 8 s it barely closes at all.
  nav::HeadwayGuard guard({}, kBaseTilt);
  const Eigen::Vector2d target(-1000.0, 0.0);
  msgs::NavEstimate est;
  est.position_valid = true;
  est.p_WB = Eigen::Vector3d(0, 0, 110);
  double v = 10.0;  // east, away from the target
  est.v_WB.x() = v;
  for (msgs::TimeNs t = 0; t < 40'000'000'000; t += kStepNs) {
    v = std::max(-10.0, v - 2.6 * 0.01);
    est.p_WB.x() += v * 0.01;
    est.v_WB.x() = v;
    CHECK(guard.Update(est, target, true, t).action == HeadwayAction::kNone);
  }
}

TEST_CASE("Headway guard: off, or not judged, it never acts", "[mission][headway]") {
  nav::HeadwayGuardParams off;
  off.enabled = false;
  nav::HeadwayGuard guard(off, kBaseTilt);
  CHECK(Fly(guard, -2.0, 60.0, [](double) { return 110.0; }).actions.empty());

  nav::HeadwayGuard idle({}, kBaseTilt);
  msgs::NavEstimate est;
  est.position_valid = true;
  for (msgs::TimeNs t = 0; t < 60'000'000'000; t += kStepNs) {
    est.p_WB.x() = -2.0 * msgs::ToSeconds(t);
    CHECK(idle.Update(est, Eigen::Vector2d(200, 0), /*judged=*/false, t).action == HeadwayAction::kNone);
  }
}

// Manual flight through the whole rig (docs/pilot.md): data/scenarios/manual_hover.yaml's
// scripted pilot takes off in altitude mode, flies north in position mode, lets go of the
// sticks in the hover scenario's 3 m/s wind, then flips the return switch with GPS good.
// Flown in one stack and on two computers (the FC flying stabilized and altitude itself).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "rig/base/bad_input.h"
#include "rig/base/msgs/topics.h"
#include "rig/config/scenario_config.h"
#include "rig/trial.h"

using namespace boomerang;
using msgs::NavState;

namespace {
std::string SourcePath(const std::string& rel) { return std::string(BOOMERANG_SOURCE_DIR) + "/" + rel; }

rig::Scenario ManualHover(const std::vector<std::string>& overrides = {}) {
  return rig::LoadScenario(SourcePath("data/scenarios/manual_hover.yaml"), overrides);
}

// The mean of a column over [t0, t1].
template <class F>
double Mean(const std::vector<rig::TrajectoryRow>& rows, double t0, double t1, F f) {
  double sum = 0.0;
  int n = 0;
  for (const rig::TrajectoryRow& r : rows) {
    if (r.t >= t0 && r.t <= t1) {
      sum += f(r);
      ++n;
    }
  }
  REQUIRE(n > 0);
  return sum / n;
}

const rig::TrajectoryRow& RowAt(const std::vector<rig::TrajectoryRow>& rows, double t) {
  for (const rig::TrajectoryRow& r : rows) {
    if (r.t >= t) return r;
  }
  return rows.back();
}

// What both timings must show of the manual flight.
void CheckManualFlight(const rig::TrialResult& r) {
  const std::vector<rig::TrajectoryRow>& rows = r.trajectory;
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), home error " << r.home_error_m);
  // The timeline's modes, then the mission's, in trajectory.csv's `mode`.
  CHECK(RowAt(rows, 5.0).mode == NavState::kAltitude);
  CHECK(RowAt(rows, 30.0).mode == NavState::kPosition);
  CHECK(RowAt(rows, 56.0).mode == NavState::kReturn);
  // Altitude mode, full throttle: the documented 3 m/s up (the set point's rate, flown).
  const double climb = Mean(rows, 4.5, 8.5, [](const rig::TrajectoryRow& w) { return w.vz; });
  CHECK(climb == Approx(3.0).margin(0.15));
  // Position mode, 0.6 forward at heading north: expo 0.3 after the 0.05 deadband gives
  // 0.463 of max_speed_mps (5 m/s), 2.3 m/s north.
  CHECK(Mean(rows, 16.0, 21.0, [](const rig::TrajectoryRow& w) { return w.vy; }) == Approx(2.31).margin(0.15));
  CHECK(std::abs(Mean(rows, 16.0, 21.0, [](const rig::TrajectoryRow& w) { return w.vx; })) < 0.2);
  // Released at 22.5 s: braked, then the position holds in the wind (the hold wander:
  // the truth's largest horizontal distance from where it was once braked).
  const rig::TrajectoryRow& braked = RowAt(rows, 27.0);
  double wander = 0.0;
  for (const rig::TrajectoryRow& w : rows) {
    if (w.t >= 27.0 && w.t <= 55.0) wander = std::max(wander, std::hypot(w.x - braked.x, w.y - braked.y));
  }
  INFO("hold wander " << wander << " m");
  CHECK(wander < 1.0);
  // The return switch with GPS good: home on GPS, and down.
  bool switch_event = false;
  for (const msgs::MissionEvent& e : r.events)
    switch_event = switch_event || e.reason.find("return switch") != std::string::npos;
  CHECK(switch_event);
  CHECK(r.outcome == "landed");
  CHECK(r.ending.kind == "home");
  CHECK(r.home_error_m < 1.5);
}
}  // namespace

TEST_CASE("A scripted pilot in one stack: climb, position hold in the wind, the return switch with GPS",
          "[pilot][manual]") {
  const rig::TrialResult r = rig::Trial(ManualHover(), 1).Run();
  CheckManualFlight(r);
  // The same scenario, seed and timeline: the same flight.
  CHECK(rig::Trial(ManualHover(), 1).Run().state_hash == r.state_hash);
}

TEST_CASE("A scripted pilot on two computers: the FC flies altitude mode, the companion position mode",
          "[pilot][manual][two_computers]") {
  const rig::Scenario s = ManualHover({"timing.profile=pc"});
  REQUIRE(s.timing.two_computers());
  const rig::TrialResult r = rig::Trial(s, 1).Run();
  CheckManualFlight(r);
  // The sticks cross the link for the companion once the pilot flies, at 25 Hz.
  int rc_messages = 0;
  for (const rig::TimingRow& t : r.timing) rc_messages += std::string(t.topic) == msgs::topics::kRc;
  CHECK(rc_messages == Approx(25 * r.sim_time_s).margin(2));  // the first frame already flies a mode
}

TEST_CASE("Without a pilot nothing of the sticks crosses the link", "[pilot][two_computers]") {
  const rig::TrialResult r =
      rig::Trial(rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"), {"timing.profile=pc", "duration_s=10"}), 1)
          .Run();
  REQUIRE_FALSE(r.timing.empty());
  for (const rig::TimingRow& t : r.timing) CHECK(std::string(t.topic) != msgs::topics::kRc);
}

TEST_CASE("A bad timeline stops the scenario's loading, naming the CSV's line and column", "[pilot]") {
  try {
    ManualHover({"pilot.timeline=" + SourcePath("data/scenarios/hover.yaml")});
    FAIL("a YAML file taken for a timeline");
  } catch (const BadInput& e) {
    CHECK(std::string(e.what()).find("hover.yaml:") != std::string::npos);
    CHECK(std::string(e.what()).find("column 't_ns'") != std::string::npos);
  }
  // An empty timeline is no pilot: the route flies.
  CHECK_FALSE(ManualHover({"pilot.timeline=''"}).pilot.enabled());
}

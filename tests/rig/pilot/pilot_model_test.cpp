// The synthetic pilot (rig/pilot/pilot_model.h): seeded, inside its area, the path it is
// asked for, and an ordinary input to the rig (its sticks replay as a timeline).
#include "rig/pilot/pilot_model.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "nav/control/stick_shaping.h"
#include "rig/base/bad_input.h"
#include "rig/config/scenario_config.h"
#include "rig/trial.h"

using namespace boomerang;

namespace {
rig::PilotModelParams Model() {
  rig::PilotModelParams m;
  m.enabled = true;
  m.path_length_m = 1500.0;
  m.area_min_m = Eigen::Vector2d(-400, -500);
  m.area_max_m = Eigen::Vector2d(400, 500);
  return m;
}

nav::ManualControlParams Manual() {
  nav::ManualControlParams p;
  p.max_speed_mps = 8.0;
  return p;
}

rig::PilotPlan Plan(const rig::PilotModelParams& m, std::uint64_t seed) {
  return rig::PlanPilotFlight(m, Manual(), Eigen::Vector2d(150, -60), 0.0, Rng::Stream(seed, "pilot"));
}

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double l = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}
}  // namespace

TEST_CASE("Pilot model: the same seed plans the same sticks, another seed others", "[pilot][model]") {
  const rig::PilotPlan a = Plan(Model(), 7), b = Plan(Model(), 7), c = Plan(Model(), 8);
  REQUIRE(a.rows.size() == b.rows.size());
  CHECK(rig::StickTimeline::Format(a.rows) == rig::StickTimeline::Format(b.rows));
  CHECK(rig::StickTimeline::Format(a.rows) != rig::StickTimeline::Format(c.rows));
}

TEST_CASE("Pilot model: every planned path stays in the area and has the length asked", "[pilot][model]") {
  const rig::PilotModelParams m = Model();
  int loops = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const rig::PilotPlan p = Plan(m, seed);
    INFO("seed " << seed);
    for (const Eigen::Vector2d& q : p.path_W) {
      CHECK(q.x() >= m.area_min_m.x());
      CHECK(q.x() <= m.area_max_m.x());
      CHECK(q.y() >= m.area_min_m.y());
      CHECK(q.y() <= m.area_max_m.y());
    }
    // The track is sampled a second apart, so its polyline is a little short of the arcs;
    // the last leg's turn is flown whole (at most 150 deg at 10 deg/s and 6 m/s: 90 m).
    CHECK(PathLength(p.path_W) >= 0.97 * m.path_length_m);
    CHECK(PathLength(p.path_W) <= m.path_length_m + 90.0);
    CHECK(p.path_end_s > m.path_length_m / m.speed_mps);
    CHECK(msgs::ToSeconds(p.rows.back().t) == Approx(p.path_end_s + 30.0).margin(0.25));
    for (const rig::StickRow& r : p.rows) {
      CHECK(r.mode != msgs::ManualMode::kAuto);
      CHECK(std::abs(r.pitch) <= 1.0);
    }
    loops += p.loops;
  }
  CHECK(loops > 5);  // turniness 0.5: a quarter of the legs end in a loop, where one fits
}

TEST_CASE("Pilot model: without turniness the path is straight, at the drawn speeds", "[pilot][model]") {
  rig::PilotModelParams m = Model();
  m.turniness = 0.0;
  m.stick_noise = 0.0;
  m.path_length_m = 600.0;
  m.area_min_m = Eigen::Vector2d(-5000, -5000);
  m.area_max_m = Eigen::Vector2d(5000, 5000);
  const rig::PilotPlan p = Plan(m, 3);
  CHECK(p.loops == 0);
  for (const Eigen::Vector2d& q : p.path_W) CHECK(std::abs(q.y() - (-60.0)) < 1e-6);  // east, the take-off heading
  const nav::ManualControlParams manual = Manual();
  for (const rig::StickRow& r : p.rows) {
    CHECK(r.roll == 0.0);
    CHECK(r.yaw == 0.0);
    const double speed = nav::ShapeStick(r.pitch, manual.sticks) * manual.max_speed_mps;
    CHECK((speed == Approx(0.0).margin(1e-9) || (speed >= 0.6 * m.speed_mps - 1e-9 && speed <= m.speed_mps + 1e-9)));
  }
}

TEST_CASE("Pilot model: an area without the take-off point, too small, or a speed past the mode's is refused",
          "[pilot][model]") {
  rig::PilotModelParams m = Model();
  m.area_min_m = Eigen::Vector2d(200, 0);
  CHECK_THROWS_AS(Plan(m, 1), BadInput);
  m = Model();
  m.area_min_m = Eigen::Vector2d(100, -100);
  m.area_max_m = Eigen::Vector2d(200, 0);
  CHECK_THROWS_AS(Plan(m, 1), BadInput);
  m = Model();
  m.speed_mps = 9.0;  // position mode gives 8
  CHECK_THROWS_AS(Plan(m, 1), BadInput);
}

TEST_CASE("Pilot model: a synthetic pilot's flight replays bit for bit from the pilot.csv it wrote", "[pilot][model]") {
  const std::string hover = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/hover.yaml";
  const rig::Scenario model = rig::LoadScenario(
      hover, {"pilot.model.enabled=true", "pilot.model.path_length_m=250", "pilot.model.altitude_min_m=25",
              "pilot.model.altitude_max_m=30", "pilot.model.speed_mps=5", "pilot.model.area_min_m=[-300, -300]",
              "pilot.model.area_max_m=[300, 300]", "duration_s=300"});
  const rig::TrialResult flown = rig::Trial(model, 5).Run();
  REQUIRE_FALSE(flown.pilot_rows.empty());
  INFO(flown.outcome << ": " << flown.outcome_reason);
  CHECK(flown.outcome == "landed");  // handed over at the end: home on GPS
  CHECK(flown.ending.kind == "home");
  const std::string csv = (std::filesystem::temp_directory_path() / "boomerang_pilot_replay.csv").string();
  std::ofstream(csv) << rig::StickTimeline::Format(flown.pilot_rows);
  const rig::Scenario replay = rig::LoadScenario(hover, {"pilot.timeline=" + csv, "duration_s=300"});
  const rig::TrialResult again = rig::Trial(replay, 5).Run();
  std::remove(csv.c_str());
  CHECK(again.state_hash == flown.state_hash);
}

TEST_CASE("A pilot is a timeline or a model, not both", "[pilot][model]") {
  const std::string hover = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/hover.yaml";
  CHECK_THROWS_AS(
      rig::LoadScenario(hover, {"pilot.model.enabled=true", "pilot.model.area_min_m=[-300, -300]",
                                "pilot.model.area_max_m=[300, 300]", "pilot.timeline=../pilots/hover_hold_return.csv"}),
      BadInput);
  // The model's area is checked when the scenario loads.
  CHECK_THROWS_AS(rig::LoadScenario(hover, {"pilot.model.enabled=true"}), BadInput);
}

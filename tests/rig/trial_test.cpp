#include "rig/trial.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "rig/config/scenario_config.h"

using namespace boomerang;

namespace {
std::string ScenarioPath(const std::string& name) {
  return std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml";
}

// The bytes trajectory.csv would hold.
std::string CsvOf(const rig::TrialResult& r) {
  const std::string path = std::string(BOOMERANG_SOURCE_DIR) + "/build-test-scenarios/csv_" + r.state_hash + ".csv";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  rig::WriteTrajectoryCsv(path, r.trajectory);
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST_CASE("Same scenario and seed give the same hash and bytes, another seed differs", "[trial][determinism]") {
  const auto s = rig::LoadScenario(ScenarioPath("hover"), {"duration_s=15"});
  const auto a = rig::Trial(s, 7).Run();
  const auto b = rig::Trial(s, 7).Run();
  const auto c = rig::Trial(s, 8).Run();
  CHECK(a.state_hash == b.state_hash);
  CHECK(CsvOf(a) == CsvOf(b));
  CHECK(a.state_hash != c.state_hash);
  CHECK(CsvOf(a) != CsvOf(c));
}

TEST_CASE("Golden state hashes of the reference scenarios", "[trial][golden]") {
  // data/golden/state_hashes.json is rewritten only by tools/update-golden.sh, in a
  // commit that says why the simulated path changed.
  std::ifstream in(std::string(BOOMERANG_SOURCE_DIR) + "/data/golden/state_hashes.json");
  REQUIRE(in);
  const auto golden = nlohmann::json::parse(in);
  REQUIRE(golden.size() >= 3);
  for (const auto& [name, entry] : golden.items()) {
    INFO("scenario " << name);
    const auto s = rig::LoadScenario(ScenarioPath(name));
    rig::TrialOptions opt;
    opt.record_trajectory = false;
    const auto r = rig::Trial(s, entry.at("seed").get<std::uint64_t>(), opt).Run();
    CHECK(r.state_hash == entry.at("state_hash").get<std::string>());
    CHECK(r.outcome == entry.at("outcome").get<std::string>());
  }
}

TEST_CASE("Hover holds altitude and position with the tuned gains", "[trial][flight]") {
  const auto s = rig::LoadScenario(ScenarioPath("hover"));
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const auto r = rig::Trial(s, seed).Run();
    REQUIRE(r.outcome == "landed");
    const auto& hold = r.metrics.at("legs").at(0);
    CHECK(hold.at("hold_window_s").get<double>() >= 30.0);
    CHECK(hold.at("hold_max_alt_error_m").get<double>() <= 0.3);
    // Station keeping: within 1 m of where it hovers. The absolute error against the
    // true take-off point (hold_max_pos_error_m) also carries the GPS's slow wander
    // since take-off, which no controller can see; it is reported, and bounded loosely.
    CHECK(hold.at("hold_max_wander_m").get<double>() <= 1.0);
    CHECK(hold.at("hold_max_pos_error_m").get<double>() <= 3.0);
  }
}

TEST_CASE("The paper gains fly the hover stably and land", "[trial][flight]") {
  // The paper's loops are slow (about 25 s to climb the 10 m), so the flight gets 200 s
  // to finish the hold and the landing. A height loop this slow kept the motors near
  // hover thrust on the ground until the landing capped the thrust on ground contact:
  // the wind then pushed the vehicle across the field until the time ran out.
  const auto s = rig::LoadScenario(ScenarioPath("hover"), {"control.profile=paper", "duration_s=200"});
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const auto r = rig::Trial(s, seed).Run();
    // Landed: no crash, no timeout. The paper gains do not hold +-1 m through the whole
    // hold on every seed (docs/control.md), but they never run away.
    REQUIRE(r.outcome == "landed");
    CHECK(r.metrics.at("max_height_m").get<double>() <= 12.0);
    CHECK(r.home_error_m <= 3.0);
  }
}

TEST_CASE("In a 9 m/s wind the hover lands level within 1.5 s of touchdown", "[trial][flight]") {
  // The vehicle comes down leaning 13 deg into the wind. Before the landing levelled the
  // attitude setpoint and held the attitude integrals at ground contact, the loops kept
  // asking for that lean on the ground: the vehicle stood tipped on two legs, one motor
  // stopped and three near hover, and was never declared landed (the 90 s ran out).
  const auto s = rig::LoadScenario(ScenarioPath("hover"), {"environment.wind.speed_mps=9", "duration_s=90"});
  const auto r = rig::Trial(s, 1).Run();
  REQUIRE(r.outcome == "landed");
  double descend_t = -1.0, landed_t = -1.0;
  for (const msgs::MissionEvent& e : r.events) {
    if (e.to == msgs::NavState::kDescend) descend_t = msgs::ToSeconds(e.t);
    if (e.to == msgs::NavState::kLanded) landed_t = msgs::ToSeconds(e.t);
  }
  REQUIRE(descend_t > 0.0);
  // Touchdown: the first recorded row of the descent at rest on the ground.
  const double rest_z = r.trajectory.front().z;
  double touchdown_t = -1.0, max_tilt_on_ground = 0.0;
  for (const rig::TrajectoryRow& row : r.trajectory) {
    if (row.t <= descend_t) continue;
    if (touchdown_t < 0.0 && row.z < rest_z + 0.01 && std::abs(row.vz) < 0.05) touchdown_t = row.t;
    if (touchdown_t >= 0.0)
      max_tilt_on_ground = std::max({max_tilt_on_ground, std::abs(row.roll), std::abs(row.pitch)});
  }
  REQUIRE(touchdown_t > 0.0);
  CHECK(landed_t - touchdown_t <= 1.5);
  CHECK(max_tilt_on_ground < 0.02);  // rad: standing on its four legs
  CHECK(r.home_error_m <= 3.0);
}

TEST_CASE("The point-to-point step reaches the target without overshoot", "[trial][flight]") {
  // The destination lives in the nav's GPS frame, so whether the true vehicle ends within
  // 1 m depends on how far the GPS error wandered since take-off (about 1-2 m over the
  // 100 s with an M8N-class receiver): the 1 m criterion is judged on the nav's own
  // estimate (nav_*), the overshoot on both, and the true error bounded by the GPS.
  const auto s = rig::LoadScenario(ScenarioPath("ptp_step"));
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const auto r = rig::Trial(s, seed).Run();
    REQUIRE(r.outcome == "landed");
    int steps = 0;
    for (const auto& leg : r.metrics.at("legs")) {
      if (leg.at("kind") != "step") continue;
      ++steps;
      CHECK(leg.at("overshoot_pct").get<double>() <= 5.0);
      CHECK(leg.at("nav_overshoot_pct").get<double>() <= 5.0);
      CHECK(leg.at("nav_settled").get<bool>());
      CHECK(leg.at("nav_settling_time_s").get<double>() < 30.0);
      CHECK(leg.at("min_error_m").get<double>() <= 3.0);
    }
    CHECK(steps == 2);
  }
}

TEST_CASE("Jammer loiter: the nav detects the jamming and holds on dead reckoning", "[trial][flight]") {
  const auto s = rig::LoadScenario(ScenarioPath("jammer_loiter"));
  const auto r = rig::Trial(s, 1).Run();
  CHECK(r.outcome == "landed");
  REQUIRE(r.metrics.contains("jam_detected_at_s"));
  REQUIRE(r.metrics.contains("hold_drift_max_m"));
  CHECK(r.metrics.at("hold_duration_s").get<double>() >= 59.0);
  bool saw_hold = false;
  for (const auto& e : r.events) saw_hold |= e.to == msgs::NavState::kHold;
  CHECK(saw_hold);
}

TEST_CASE("The camera renders frames and never changes the flight", "[trial][camera]") {
  const auto s = rig::LoadScenario(ScenarioPath("hover"), {"duration_s=4"});
  auto with_camera = s;
  with_camera.camera.enabled = true;
  const auto plain = rig::Trial(s, 5).Run();
  const auto seen = rig::Trial(with_camera, 5).Run();
  CHECK(plain.camera_frames == 0);
  CHECK(seen.camera_frames == 80);  // 20 Hz for 4 s
  CHECK_FALSE(seen.camera_backend.empty());
  CHECK(seen.state_hash == plain.state_hash);
}

// The acceptance runs: whole return-home missions, camera and vision on. Each
// seed is its own test case, so ctest runs them side by side.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "rig/config/scenario_config.h"
#include "rig/trial.h"
#include "tests/support/camera_golden.h"
#include "tests/support/skip.h"

using namespace boomerang;

namespace {
std::string ScenarioPath(const std::string& name) {
  return std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml";
}

bool HaveAutzen() { return !testing::AutzenDataDir().empty(); }

rig::TrialResult Fly(const std::string& name, std::uint64_t seed, const std::vector<std::string>& overrides = {}) {
  const rig::Scenario s = rig::LoadScenario(ScenarioPath(name), overrides);
  rig::TrialOptions options;
  options.record_trajectory = false;
  return rig::Trial(s, seed, options).Run();
}

double Metric(const rig::TrialResult& r, const char* key) {
  REQUIRE(r.metrics.contains(key));
  return r.metrics[key].get<double>();
}

// The bar for a return home: landed within 3 m of the take-off point, the
// localisation RMSE (home frame) within 2 m, a map fix on 90 % of the GPS-less frames.
void CheckReturnHome(const rig::TrialResult& r) {
  // Reported on success too: the figures the issue asks for, per seed, in the test log.
  WARN(r.scenario << " seed " << r.seed << ": " << r.outcome << ", home_error_m " << r.home_error_m << ", loc_rmse_m "
                  << r.metrics.value("loc_rmse_m", -1.0) << ", loc_max_error_m "
                  << r.metrics.value("loc_max_error_m", -1.0) << ", loc_abs_rmse_m "
                  << r.metrics.value("loc_abs_rmse_m", -1.0) << ", fix_rate " << r.metrics.value("fix_rate", -1.0)
                  << ", time_to_home_s " << r.metrics.value("time_to_home_s", -1.0) << ", gps_lost_at_m "
                  << r.metrics.value("gps_lost_at_m", -1.0));
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());
  CHECK(r.outcome == "landed");
  CHECK(r.ending.kind == "home");
  CHECK(r.home_error_m <= 3.0);
  CHECK(Metric(r, "loc_rmse_m") <= 2.0);
  CHECK(Metric(r, "fix_rate") >= 0.9);
  CHECK(Metric(r, "gps_lost_at_m") > 400.0);
  CHECK(Metric(r, "map_points") > 1000);
  CHECK(Metric(r, "time_to_home_s") > 0.0);
}

// Seed 1 of each camera scenario is pinned: the truth's state hash over every tick must
// be the golden one of this EGL backend. A backend with no goldens is reported here (and
// as a ctest skip by "This EGL backend has camera goldens").
void CheckCameraGolden(const rig::TrialResult& r) {
  const nlohmann::json goldens = testing::LoadCameraGoldens();
  if (!goldens.contains(r.camera_backend)) {
    WARN("no camera golden for the EGL backend '"
         << r.camera_backend << "': the state hash is not checked (tools/update-golden.sh adds it)");
    return;
  }
  const nlohmann::json& pinned = goldens.at(r.camera_backend);
  INFO("backend " << r.camera_backend << ", scenario " << r.scenario);
  REQUIRE(pinned.contains(r.scenario));
  const nlohmann::json& g = pinned.at(r.scenario);
  REQUIRE(g.at("seed").get<std::uint64_t>() == r.seed);
  CHECK(r.state_hash == g.at("state_hash").get<std::string>());
  CHECK(r.outcome == g.at("outcome").get<std::string>());
}
}  // namespace

TEST_CASE("This EGL backend has camera goldens", "[mission][golden]") {
  // A short flight with the camera on names the backend that draws its frames.
  const rig::TrialResult r = Fly("return_home_generated", 1, {"duration_s=0.2"});
  const nlohmann::json goldens = testing::LoadCameraGoldens();
  if (!goldens.contains(r.camera_backend)) {
    BOOMERANG_SKIP("no camera golden for the EGL backend '" << r.camera_backend
                                                            << "': run tools/update-golden.sh to add it");
  }
  for (const char* scenario : testing::kCameraGoldenScenarios) {
    if (testing::NeedsAutzen(scenario) && !HaveAutzen()) continue;
    INFO("scenario " << scenario);
    CHECK(goldens.at(r.camera_backend).contains(scenario));
  }
}

#define RETURN_HOME_AUTZEN(seed)                                                              \
  TEST_CASE("return_home_autzen seed " #seed " lands home", "[mission][autzen]") {            \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path"); \
    const rig::TrialResult r = Fly("return_home_autzen", seed);                               \
    CheckReturnHome(r);                                                                       \
    if (seed == 1) CheckCameraGolden(r);                                                      \
  }
RETURN_HOME_AUTZEN(1)
RETURN_HOME_AUTZEN(2)
RETURN_HOME_AUTZEN(3)
RETURN_HOME_AUTZEN(4)
RETURN_HOME_AUTZEN(5)

// The same mission on the paper's two computers with Jetson TX2 timing (timing.md): the
// vision's results arrive 70-100 ms after their frames and are fused at capture time.
#define RETURN_HOME_AUTZEN_JETSON(seed)                                                                                \
  TEST_CASE("return_home_autzen_jetson seed " #seed " lands home", "[mission][autzen][two_computers]") {               \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");                          \
    const rig::TrialResult r = Fly("return_home_autzen_jetson", seed);                                                 \
    CheckReturnHome(r);                                                                                                \
    WARN("frame_drop_rate " << Metric(r, "frame_drop_rate") << ", vision_latency_median_ms "                           \
                            << Metric(r, "vision_latency_median_ms") << ", p95 " << Metric(r, "vision_latency_p95_ms") \
                            << ", link_loss_rate " << Metric(r, "link_loss_rate"));                                    \
    /* The TX2's camera latency alone is 66 ms: results are late, not instant. */                                      \
    CHECK(Metric(r, "vision_latency_median_ms") > 66.0);                                                               \
    CHECK(r.metrics.at("fc_failsafe").at("engagements") == 0);                                                         \
    if (seed == 1) CheckCameraGolden(r);                                                                               \
  }
RETURN_HOME_AUTZEN_JETSON(1)
RETURN_HOME_AUTZEN_JETSON(2)
RETURN_HOME_AUTZEN_JETSON(3)
RETURN_HOME_AUTZEN_JETSON(4)
RETURN_HOME_AUTZEN_JETSON(5)

// The paper's Fig. 1 flown by a pilot's sticks (docs/pilot.md): take-off in altitude
// mode, a curved outbound path with a loop and a 20 m climb in position mode, jammed 560 m
// out; the mission retraces the path flown, loop included, and lands home.
#define MANUAL_FIG1_AUTZEN(seed)                                                                              \
  TEST_CASE("manual_fig1_autzen seed " #seed " returns over its flown loop and lands home",                   \
            "[mission][autzen][pilot]") {                                                                     \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");                 \
    const rig::TrialResult r = Fly("manual_fig1_autzen", seed);                                               \
    CheckReturnHome(r);                                                                                       \
    bool over_the_path_flown = false;                                                                         \
    for (const auto& e : r.events) {                                                                          \
      over_the_path_flown = over_the_path_flown || e.reason.find("over the path flown") != std::string::npos; \
    }                                                                                                         \
    CHECK(over_the_path_flown);                                                                               \
    if (seed == 1) CheckCameraGolden(r);                                                                      \
  }
MANUAL_FIG1_AUTZEN(1)
MANUAL_FIG1_AUTZEN(2)

namespace {
// The mission's notes of the headway guard (docs/failsafes.md): "wind: ... tilt allowance".
int TiltRaises(const rig::TrialResult& r) {
  int n = 0;
  for (const auto& e : r.events) n += e.reason.find("tilt allowance") != std::string::npos ? 1 : 0;
  return n;
}
}  // namespace

// A 10 m/s wind: beyond the route's 15 deg tilt cap (about 9.5 m/s of airspeed), so the
// headway guard must raise the allowance, or the drone is blown off its map (it was:
// a timeout 917 m from home before the guard).
#define RETURN_HOME_AUTZEN_WIND10(n)                                                                                \
  TEST_CASE("return_home_autzen_wind10 seed " #n " gets home in a 10 m/s wind", "[mission][autzen][wind]") {        \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");                       \
    const rig::TrialResult r = Fly("return_home_autzen_wind10", n);                                                 \
    WARN(r.scenario << " seed " << r.seed << ": " << r.outcome << ", ending " << r.ending.kind << ", home_error_m " \
                    << r.home_error_m << ", fix_rate " << r.metrics.value("fix_rate", -1.0) << ", tilt raises "     \
                    << TiltRaises(r));                                                                              \
    INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());                 \
    CHECK(r.outcome == "landed");                                                                                   \
    CHECK(r.ending.kind == "home");                                                                                 \
    CHECK(r.home_error_m <= 5.0);                                                                                   \
    CHECK(TiltRaises(r) >= 1);                                                                                      \
  }
RETURN_HOME_AUTZEN_WIND10(1)
RETURN_HOME_AUTZEN_WIND10(2)

// 14 m/s: beyond the airframe's rating. Getting home is not promised; a fly-away is
// never allowed: it lands home or short of it, by the headway guard's choice.
#define RETURN_HOME_AUTZEN_WIND14(n)                                                                                 \
  TEST_CASE("return_home_autzen_wind14 seed " #n " never flies away in a 14 m/s wind", "[mission][autzen][wind]") {  \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");                        \
    const rig::TrialResult r = Fly("return_home_autzen_wind14", n);                                                  \
    WARN(r.scenario << " seed " << r.seed << ": " << r.outcome << ", ending " << r.ending.kind << " "                \
                    << r.ending.reason << ", home_error_m " << r.home_error_m << ", tilt raises " << TiltRaises(r)); \
    INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());                  \
    CHECK(r.outcome == "landed");                                                                                    \
    CHECK(r.ending.kind != "fly_away");                                                                              \
    if (r.ending.kind == "short") CHECK(r.ending.reason == "wind");                                                  \
    CHECK(TiltRaises(r) >= 3); /* to the full 30 deg */                                                              \
  }
RETURN_HOME_AUTZEN_WIND14(1)
RETURN_HOME_AUTZEN_WIND14(2)

// The map made useless (the camera dark from the jam on): the nav must notice it is lost
// and land near where it noticed, not fly on (a timeout 1613 m from home before the
// lost-position failsafe).
TEST_CASE("return_home_autzen_dark: lost without the camera, it lands short instead of flying away",
          "[mission][autzen][lost]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  const rig::TrialResult r = Fly("return_home_autzen_dark", 1);
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());
  const nlohmann::json& health = r.metrics.at("nav_health");
  WARN("dark seed 1: " << r.outcome << ", ending " << r.ending.kind << " " << r.ending.reason << ", lost at "
                       << health.at("first_lost_at_s") << " s, landed " << r.ending.from_decision_m
                       << " m from where it decided, " << r.home_error_m << " m from home");
  CHECK(r.outcome == "landed");
  CHECK(r.ending.kind == "short");
  CHECK(r.ending.reason == "lost");
  // Lost within lost_after_s (90 s) of the last frame (127.9 s); degraded 1 s after it
  // (camera_silent_after_s: the camera said nothing more).
  CHECK(health.at("first_degraded_at_s").get<double>() == Approx(128.9).margin(0.1));
  CHECK(health.at("first_lost_at_s").get<double>() <= 128.0 + 90.0);
  // It decides at once (the camera is silent: no wait can bring a fix back) and lands
  // within the bound of docs/failsafes.md.
  CHECK(r.ending.decided_at_s == Approx(health.at("first_lost_at_s").get<double>()).margin(0.1));
  CHECK(r.ending.from_decision_m < 250.0);
}

// The return starting 308 m beyond the orthophoto's west edge, over no-data fill: the
// camera is blind there (degraded), the estimate dead-reckons back to the map, re-acquires
// it on the retraced route and gets home.
#define RETURN_HOME_EDGE(n)                                                                                       \
  TEST_CASE("return_home_autzen_edge seed " #n ": from beyond the map's edge, back on dead reckoning",            \
            "[mission][autzen][lost]") {                                                                          \
    if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");                     \
    const rig::TrialResult r = Fly("return_home_autzen_edge", n);                                                 \
    const nlohmann::json& health = r.metrics.at("nav_health");                                                    \
    WARN("edge seed " << n << ": " << r.outcome << ", ending " << r.ending.kind << " " << r.ending.reason << ", " \
                      << r.home_error_m << " m from home, degraded " << health.at("degraded_s") << " s from "     \
                      << health.at("first_degraded_at_s") << " s, lost " << health.at("lost_s")                   \
                      << " s, loc_max_error_m " << r.metrics.value("loc_max_error_m", -1.0));                     \
    INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());               \
    CHECK(r.outcome == "landed");                                                                                 \
    CHECK(r.ending.kind != "fly_away");                                                                           \
    /* Blind over the fill before the jam: the monitor says so. */                                                \
    CHECK(health.at("first_degraded_at_s").get<double>() > 0.0);                                                  \
    CHECK(health.at("first_degraded_at_s").get<double>() < Metric(r, "gps_lost_at_s"));                           \
    CHECK(r.ending.kind == "home");                                                                               \
    CHECK(r.home_error_m <= 5.0);                                                                                 \
  }
RETURN_HOME_EDGE(1)
RETURN_HOME_EDGE(2)

// The sensor and motor failsafes on a whole flight (docs/failsafes.md): a fault that must
// trip each, named in the fault's record, and the landing it makes.
TEST_CASE("A stuck barometer is caught, left out of the filter, and the drone lands in place",
          "[mission][autzen][faults]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  const rig::TrialResult r = Fly("return_home_autzen", 1, {"faults=[{component: baro, type: stuck, start_s: 60}]"});
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());
  REQUIRE(r.faults.size() == 1);
  CHECK(r.faults[0].detected_at_s == Approx(60.5).margin(0.1));  // 25 samples at 50 Hz
  CHECK(r.faults[0].detected_by == "nav health: barometer stuck");
  CHECK(r.outcome == "landed");
  CHECK(r.ending.kind == "short");
  CHECK(r.ending.reason == "sensor");
  CHECK(r.ending.decided_at_s == Approx(61.5).margin(0.1));  // critical_after_s later
  CHECK(r.ending.from_decision_m < 10.0);
}

namespace {
// 40 % of motor 1's thrust gone at 60 s: caught within 4 s, named, landed where it was.
void CheckWeakMotorCaught(const std::string& scenario) {
  const rig::TrialResult r =
      Fly(scenario, 1, {"faults=[{component: motor, type: thrust_loss, motor: 1, severity: 0.4, start_s: 60}]"});
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());
  REQUIRE(r.faults.size() == 1);
  CHECK(r.faults[0].detected_by == "nav health: motor failing");
  CHECK(r.faults[0].detected_at_s - 60.0 < 4.0);
  bool named = false;
  for (const auto& e : r.events) named = named || e.reason.find("motor failsafe: motor 1 ") == 0;
  CHECK(named);
  CHECK(r.outcome == "landed");
  CHECK(r.ending.kind == "short");
  CHECK(r.ending.reason == "motor");
  CHECK(r.ending.from_decision_m < 20.0);
}
}  // namespace

TEST_CASE("A motor that lost 40 % of its thrust is caught and the drone lands in place", "[mission][autzen][faults]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  CheckWeakMotorCaught("return_home_autzen");
}

// On the two computers the stabiliser runs on the flight controller: its own motor
// monitor reports the failing motor in /drone/status/drone, and the companion lands.
TEST_CASE("On two computers the flight controller's motor monitor catches a weak motor and the drone lands in place",
          "[mission][autzen][faults][two_computers]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  CheckWeakMotorCaught("return_home_autzen_jetson");
}

TEST_CASE("A frozen camera's frames are refused, the monitor names it, and nothing flies away",
          "[mission][autzen][faults]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  const rig::TrialResult r = Fly("return_home_autzen", 1, {"faults=[{component: camera, type: frozen, start_s: 120}]"});
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), metrics " << r.metrics.dump());
  REQUIRE(r.faults.size() == 1);
  CHECK(r.faults[0].detected_by == "nav health: camera frozen");
  CHECK(r.faults[0].detected_at_s == Approx(120.3).margin(0.05));  // the third repeat at 10 Hz
  CHECK(Metric(r, "map_fixes") > 0);                               // before the fault
  CHECK(r.ending.kind == "short");
  CHECK(r.ending.reason == "lost");
}

#define RETURN_HOME_GENERATED(seed)                                                      \
  TEST_CASE("return_home_generated seed " #seed " lands home", "[mission][generated]") { \
    const rig::TrialResult r = Fly("return_home_generated", seed);                       \
    CheckReturnHome(r);                                                                  \
    if (seed == 1) CheckCameraGolden(r);                                                 \
  }
RETURN_HOME_GENERATED(1)
RETURN_HOME_GENERATED(2)
RETURN_HOME_GENERATED(3)
RETURN_HOME_GENERATED(4)
RETURN_HOME_GENERATED(5)

TEST_CASE("no_gps_from_start flies its loop on the camera and lands within 5 m", "[mission]") {
  const rig::TrialResult a = Fly("no_gps_from_start", 1);
  INFO("outcome " << a.outcome << ", metrics " << a.metrics.dump());
  CHECK(a.outcome == "landed");
  CHECK(a.home_error_m <= 5.0);
  CHECK(Metric(a, "odometry_fixes") > 50);
  // Deterministic: the same seed again gives the same truth, tick for tick.
  const rig::TrialResult b = Fly("no_gps_from_start", 1);
  CHECK(a.state_hash == b.state_hash);
  CheckCameraGolden(a);
}

TEST_CASE("A 5 s camera blackout on the way home is bridged on dead reckoning", "[mission]") {
  const std::string world = HaveAutzen() ? "return_home_autzen" : "return_home_generated";
  const double start = HaveAutzen() ? 160.0 : 300.0;  // on the way home, GPS long gone
  const rig::TrialResult r =
      Fly(world, 1, {"camera.blackout.start_s=" + std::to_string(start), "camera.blackout.duration_s=5"});
  INFO("outcome " << r.outcome << ", metrics " << r.metrics.dump());
  CHECK(r.outcome == "landed");
  CHECK(r.home_error_m <= 3.0);
  CHECK(Metric(r, "loc_max_error_m") <= 5.0);
  // No frame reached the nav for those 5 s; frames came right before and after.
  int inside = 0, before = 0, after = 0;
  for (const rig::VisionLogRow& row : r.vision_log) {
    if (row.t >= start && row.t < start + 5.0) ++inside;
    if (row.t >= start - 1.0 && row.t < start) ++before;
    if (row.t >= start + 5.0 && row.t < start + 6.0) ++after;
  }
  CHECK(inside == 0);
  CHECK(before == 10);
  CHECK(after == 10);
  // With the GPS good, a frame that neither maps nor checks the GPS (both every 5th, and
  // every frame the gate refuses the GPS) is not processed: 4 in 5 in cruise. Without
  // the GPS every frame is.
  int cruise_with_gps = 0, unused_with_gps = 0, unused_without_gps = 0;
  for (const rig::VisionLogRow& row : r.vision_log) {
    const bool unused = row.reason.rfind("unused", 0) == 0;
    if (unused) CHECK(row.features == 0);
    if (!row.gps_good) {
      unused_without_gps += unused;
    } else if (row.height_true_m > 50.0) {
      ++cruise_with_gps;
      unused_with_gps += unused;
    }
  }
  REQUIRE(cruise_with_gps > 500);
  CHECK(unused_without_gps == 0);
  CHECK(unused_with_gps >= cruise_with_gps * 7 / 10);
  CHECK(unused_with_gps <= cruise_with_gps * 4 / 5);
}

TEST_CASE("A GPS that jumps away is caught on the map and the drone still comes home", "[mission][autzen]") {
  if (!HaveAutzen()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  const rig::TrialResult r = Fly("return_home_spoofed", 1);
  INFO("outcome " << r.outcome << ", metrics " << r.metrics.dump());
  // The jump comes at 100 s; the filter refuses it, the map agrees with the estimate.
  REQUIRE(r.metrics.contains("spoof_detected_at_s"));
  CHECK(Metric(r, "spoof_detected_at_s") >= 100.0);
  CHECK(Metric(r, "spoof_detected_at_s") <= 101.5);
  bool returned_for_spoofing = false;
  for (const auto& e : r.events) {
    returned_for_spoofing = returned_for_spoofing || e.reason.find("GPS spoofed") != std::string::npos;
  }
  CHECK(returned_for_spoofing);
  CHECK(r.outcome == "landed");
  CHECK(r.home_error_m <= 3.0);
  CHECK(Metric(r, "loc_max_error_m") <= 5.0);
  CheckCameraGolden(r);
}

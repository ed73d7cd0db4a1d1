// The pieces of `boomerang trials` that are pure functions: seeds, sampling, the
// overrides a sample becomes, the trials section's checks, the results file, the summary.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "rig/config/config_node.h"
#include "rig/config/scenario_config.h"
#include "tools/trials/results_file.h"
#include "tools/trials/trial_sampler.h"
#include "tools/trials/trials_config.h"
#include "tools/trials/trials_summary.h"

namespace {
using boomerang::rig::ConfigError;
using nlohmann::ordered_json;
namespace fs = std::filesystem;

const std::string kSmall = std::string(BOOMERANG_SOURCE_DIR) + "/tests/data/trials_small.yaml";
const std::string kAutzen = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/trials_autzen.yaml";

boomerang::tools::trials::TrialSampler SamplerFor(const std::string& path,
                                                  const std::vector<std::string>& overrides = {}) {
  return {boomerang::tools::trials::LoadTrialsParams(path, overrides), boomerang::rig::LoadScenario(path, overrides)};
}

std::string TempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("boomerang_trials_test_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
}  // namespace

TEST_CASE("Wilson interval matches the published 95/100 figures and stays in [0, 1]") {
  const auto [lo, hi] = boomerang::tools::trials::WilsonInterval(95, 100);
  CHECK(lo == Approx(0.88825).margin(1e-5));
  CHECK(hi == Approx(0.97846).margin(1e-5));
  const auto [lo_all, hi_all] = boomerang::tools::trials::WilsonInterval(300, 300);
  CHECK(lo_all == Approx(0.98736).margin(1e-5));
  CHECK(hi_all <= 1.0);
  CHECK(boomerang::tools::trials::WilsonInterval(0, 10).first == 0.0);
  CHECK(boomerang::tools::trials::WilsonInterval(0, 0).second == 1.0);
}

TEST_CASE("Quantile interpolates between order statistics like NumPy") {
  const std::vector<double> v = {1, 2, 3, 4};
  CHECK(boomerang::tools::trials::Quantile(v, 0.5) == Approx(2.5));
  CHECK(boomerang::tools::trials::Quantile(v, 0.95) == Approx(3.85));
  CHECK(boomerang::tools::trials::Quantile(v, 0.0) == 1.0);
  CHECK(boomerang::tools::trials::Quantile(v, 1.0) == 4.0);
  CHECK(std::isnan(boomerang::tools::trials::Quantile({}, 0.5)));
}

TEST_CASE("Trial seeds follow from the run seed and the index only, and differ") {
  using boomerang::tools::trials::TrialSeed;
  CHECK(TrialSeed(1, 0) == TrialSeed(1, 0));
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 1000; ++i) seeds.insert(TrialSeed(1, i));
  for (int i = 0; i < 1000; ++i) seeds.insert(TrialSeed(2, i));
  CHECK(seeds.size() == 2000);
}

TEST_CASE("A sample stays in its ranges and lists and is the same every time") {
  const auto sampler = SamplerFor(kSmall);
  std::set<double> noise_scales;
  for (int i = 0; i < 200; ++i) {
    const auto t = sampler.Sample(5, i);
    CHECK(t.seed == boomerang::tools::trials::TrialSeed(5, i));
    const double wind = t.values["wind_speed_mps"].get<double>();
    CHECK(wind >= 0.0);
    CHECK(wind <= 3.0);
    const auto seed = t.values["world_seed"].get<std::uint64_t>();
    CHECK(seed >= 1);
    CHECK(seed <= 1000);
    noise_scales.insert(t.values["sensor_noise_scale"].get<double>());
  }
  CHECK(noise_scales == std::set<double>{0.5, 1.0, 2.0});
  CHECK(sampler.Sample(5, 17).overrides == sampler.Sample(5, 17).overrides);
  CHECK(sampler.Sample(5, 17).overrides != sampler.Sample(5, 18).overrides);
}

TEST_CASE("The overrides of a sample make a scenario with exactly the sampled values") {
  const auto sampler = SamplerFor(kSmall);
  const auto t = sampler.Sample(5, 3);
  const auto s = boomerang::rig::LoadScenario(kSmall, t.overrides);
  CHECK(s.environment.wind.speed_mps == t.values["wind_speed_mps"].get<double>());
  CHECK(s.environment.turbulence.enabled);
  CHECK(s.environment.turbulence.w20_mps == t.values["gust_w20_mps"].get<double>());
  CHECK(s.world.type == boomerang::render::WorldParams::Type::kGenerated);
  CHECK(s.world.generated.seed == t.values["world_seed"].get<std::uint64_t>());
  CHECK(s.camera.params.contrast == t.values["contrast"].get<double>());
  CHECK(s.camera.params.exposure_gain == t.values["brightness"].get<double>());
  CHECK(s.camera.calibration_error.focal_scale == 1.0 + t.values["camera_focal_error"].get<double>());
  CHECK(s.jammer.switch_on_distance_m == t.values["jammer_distance_m"].get<double>());
  CHECK(s.nav.mission.takeoff_height_m == t.values["cruise_altitude_m"].get<double>());
  // The nav's camera model carries the calibration error; the rendered camera does not.
  const auto exact = boomerang::rig::LoadScenario(kSmall);
  CHECK(s.nav.vision.camera.camera_matrix(0, 0) ==
        Approx(exact.nav.vision.camera.camera_matrix(0, 0) * s.camera.calibration_error.focal_scale));
  CHECK(s.nav.vision.camera.camera_matrix(0, 2) ==
        Approx(exact.nav.vision.camera.camera_matrix(0, 2) + t.values["camera_cx_error_px"].get<double>()));
}

TEST_CASE("The jammer's meeting point sets a straight leg on its bearing, past it by the margin") {
  const auto sampler = SamplerFor(kAutzen);
  const auto t = sampler.Sample(1, 0);
  const auto s = boomerang::rig::LoadScenario(kAutzen, t.overrides);
  REQUIRE(s.nav.mission.route.size() == 1);
  const Eigen::Vector3d end = s.nav.mission.route[0].p_W;  // home frame
  const double d = t.values["jammer_distance_m"].get<double>();
  const double bearing = t.values["jammer_bearing_deg"].get<double>();
  CHECK(end.head<2>().norm() == Approx(d + 100.0));
  CHECK(std::atan2(end.x(), end.y()) * 180.0 / M_PI == Approx(bearing));
  CHECK(end.z() == t.values["cruise_altitude_m"].get<double>());
  CHECK(s.jammer.switch_on_distance_m == d);
  CHECK(s.jammer.switch_on_origin_W == s.home.position_m);
}

TEST_CASE("Route rotation turns the scenario's route clockwise about home") {
  const auto sampler = SamplerFor(
      kSmall, {"trials.vary={route_rotation_deg: {list: [90]}}", "trials.report_parameter=route_rotation_deg"});
  const auto s = boomerang::rig::LoadScenario(kSmall, sampler.Sample(1, 0).overrides);
  REQUIRE(s.nav.mission.route.size() == 1);
  // [40, 0] (east) turned 90 degrees clockwise is [0, -40] (south).
  CHECK(s.nav.mission.route[0].p_W.x() == Approx(0.0).margin(1e-9));
  CHECK(s.nav.mission.route[0].p_W.y() == Approx(-40.0));
}

TEST_CASE("A jammer bearing without a distance to meet it at is refused") {
  CHECK_THROWS_WITH(
      SamplerFor(kSmall, {"jammer.switch_on_distance_m=0", "trials.vary={jammer_bearing_deg: {range: [0, 10]}}",
                          "trials.report_parameter=jammer_bearing_deg"}),
      Catch::Contains("trials.vary.jammer_bearing_deg"));
  CHECK_NOTHROW(SamplerFor(
      kSmall, {"trials.vary={jammer_bearing_deg: {range: [0, 10]}}", "trials.report_parameter=jammer_bearing_deg"}));
}

TEST_CASE("The trials section is strict") {
  const auto bad = [](const std::string& set, const std::string& key) {
    try {
      boomerang::tools::trials::LoadTrialsParams(kSmall, {set});
      FAIL("no error for " << set);
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(key));
    }
  };
  bad("trials.vary.gravity={range: [0, 1]}", "trials.vary.gravity");
  bad("trials.vary.wind_speed_mps={range: [3, 1]}", "trials.vary.wind_speed_mps.range");
  bad("trials.vary.wind_speed_mps={range: [0, 1], list: [2]}", "trials.vary.wind_speed_mps");
  bad("trials.vary.world={range: [0, 1]}", "trials.vary.world.range");
  bad("trials.vary.world_seed={range: [0.5, 3]}", "trials.vary.world_seed.range");
  bad("trials.vary.cruise_altitude_m={list: [1]}", "trials.vary.cruise_altitude_m.list");
  bad("trials.report_parameter=contrast_x", "trials.report_parameter");
  bad("trials.success_radius_m=5", "trials.success_radius_m");  // a scenario key now, at the top
  bad("trials.colour=red", "trials.colour");
}

TEST_CASE("ExactNumber writes the shortest text that reads back exactly") {
  for (double v : {0.1, 1.0 / 3.0, 7.556015975517408, -1e-300, 123456789.0}) {
    CHECK(std::strtod(boomerang::tools::trials::ExactNumber(v).c_str(), nullptr) == v);
  }
  CHECK(boomerang::tools::trials::ExactNumber(0.1) == "0.1");
}

TEST_CASE("A results file cut short in its last line is read without it, and repaired") {
  const std::string path = TempFile("cut.jsonl", "{\"trial\":1,\"x\":1}\n{\"trial\":0,\"x\":2}\n{\"trial\":2,\"x");
  const auto read = boomerang::tools::trials::ReadResults(path, false);
  CHECK(read.lines.size() == 2);
  CHECK(read.dropped_partial_tail);
  const std::uintmax_t good = std::string("{\"trial\":1,\"x\":1}\n{\"trial\":0,\"x\":2}\n").size();
  CHECK(fs::file_size(path) > good);
  boomerang::tools::trials::ReadResults(path, true);
  CHECK(fs::file_size(path) == good);
  boomerang::tools::trials::ResultsWriter(path).Append(ordered_json{{"trial", 2}});
  CHECK(boomerang::tools::trials::ReadResults(path, false).lines.size() == 3);
  boomerang::tools::trials::WriteSortedResults(path, boomerang::tools::trials::ReadResults(path, false).lines);
  const auto sorted = boomerang::tools::trials::ReadResults(path, false).lines;
  CHECK(sorted[0]["trial"] == 0);
  CHECK(sorted[2]["trial"] == 2);
  fs::remove(path);
}

TEST_CASE("A broken line before the last is an error naming the file and the line") {
  const std::string path = TempFile("bad.jsonl", "{\"trial\":0}\n[1, 2]\n{\"trial\":1}\n");
  try {
    boomerang::tools::trials::ReadResults(path, true);
    FAIL("no error");
  } catch (const boomerang::tools::trials::ResultsFileError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(path + ":2: not a results line"));
  }
  fs::remove(path);
}

TEST_CASE("The summary counts successes, fly-aways and failures and lists the worst first") {
  std::vector<ordered_json> lines;
  const double errors[] = {0.5, 1.0, 1.5, 2.0, 80.0};
  for (int i = 0; i < 5; ++i) {
    ordered_json l;
    l["trial"] = 4 - i;
    l["seed"] = 100 + i;
    l["outcome"] = errors[i] < 50 ? "landed" : "timeout";
    l["success"] = errors[i] < 5;
    l["fly_away"] = errors[i] > 50;
    l["ending"] = errors[i] < 5 ? "home" : (errors[i] > 50 ? "fly_away" : "short");
    if (errors[i] >= 5 && errors[i] <= 50) l["ending_reason"] = "wind";
    l["home_error_m"] = errors[i];
    l["loc_rmse_m"] = 1.0 + i;
    l["replay"] = "boomerang fly x --seed " + std::to_string(100 + i);
    lines.push_back(l);
  }
  ordered_json err;
  err["trial"] = 5;
  err["seed"] = 1;
  err["outcome"] = "error";
  err["success"] = false;
  lines.push_back(err);
  boomerang::tools::trials::TrialsSummaryInfo info;
  info.trials_requested = 7;
  info.missing = {6};
  const ordered_json s = boomerang::tools::trials::TrialsSummary(lines, info, 3);
  CHECK(s["trials"] == 6);
  CHECK(s["successes"] == 4);
  CHECK(s["fly_aways"] == 1);
  CHECK(s["endings"]["home"] == 4);
  CHECK(s["endings"]["fly_away"] == 1);
  CHECK_FALSE(s["endings"].contains("short"));
  CHECK(s["short_reasons"].empty());
  CHECK(s["outcomes"]["error"] == 1);
  CHECK(s["missing_trials"] == ordered_json::array({6}));
  CHECK(s["home_error"]["count"] == 5);
  CHECK(s["home_error"]["cep50_m"].get<double>() == Approx(1.5));
  CHECK(s["home_error"]["max_m"].get<double>() == 80.0);
  CHECK(s["loc_rmse_m"]["median"].get<double>() == Approx(3.0));
  REQUIRE(s["worst"].size() == 3);
  CHECK(s["worst"][0]["outcome"] == "error");  // no home error at all: worst
  CHECK(s["worst"][1]["home_error_m"] == 80.0);
  CHECK(s["worst"][2]["home_error_m"] == 2.0);
  const auto [lo, hi] = boomerang::tools::trials::WilsonInterval(4, 6);
  CHECK(s["success_rate_wilson95"][0].get<double>() == Approx(lo).margin(1e-6));
  CHECK(s["success_rate_wilson95"][1].get<double>() == Approx(hi).margin(1e-6));
}

TEST_CASE("The two-computer timing varies from trial to trial: compute scale, baud, loss, camera latency") {
  const std::vector<std::string> timing = {"timing.profile=jetson_tx2", "trials.vary.compute_scale={range: [1, 8]}",
                                           "trials.vary.link_baud={list: [57600, 115200, 1000000]}",
                                           "trials.vary.link_loss_rate={range: [0, 0.05]}",
                                           "trials.vary.camera_latency_s={range: [0.03, 0.1]}"};
  const auto sampler = SamplerFor(kSmall, timing);
  std::set<double> bauds;
  for (std::uint64_t i = 0; i < 12; ++i) {
    const auto t = sampler.Sample(5, i);
    std::vector<std::string> overrides = timing;
    overrides.insert(overrides.end(), t.overrides.begin(), t.overrides.end());
    const auto s = boomerang::rig::LoadScenario(kSmall, overrides);
    CHECK(s.timing.compute_scale == t.values["compute_scale"].get<double>());
    CHECK(s.link.baud == t.values["link_baud"].get<double>());
    CHECK(s.link.loss_rate == t.values["link_loss_rate"].get<double>());
    CHECK(s.timing.compute.camera_latency_s == t.values["camera_latency_s"].get<double>());
    CHECK(s.timing.compute.name == "jetson_tx2");  // the profile's other figures stay
    bauds.insert(s.link.baud);
  }
  CHECK(bauds.size() > 1);
}

TEST_CASE("The fault campaign draws one fault a trial, every kind of its list, as the scenario's faults") {
  const std::string kFaults = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/trials_faults_autzen.yaml";
  const auto sampler = SamplerFor(kFaults);
  std::set<std::string> kinds;
  for (int i = 0; i < 400; ++i) {
    const auto t = sampler.Sample(1, i);
    const std::string kind = t.values["fault"].get<std::string>();
    kinds.insert(kind);
    if (i >= 40) continue;  // loading each costs a camera model: a few are enough
    const auto s = boomerang::rig::LoadScenario(kFaults, t.overrides);
    REQUIRE(s.faults.size() == 1);
    const auto& f = s.faults[0];
    CHECK(kind == std::string(boomerang::NameOf(boomerang::rig::kFaultComponentNames, f.component)) + "." +
                      boomerang::NameOf(boomerang::rig::kFaultTypeNames, f.type));
    CHECK(f.start_s == t.values["fault_start_s"].get<double>());
    CHECK(f.severity == t.values["fault_severity"].get<double>());
    CHECK(std::isinf(f.duration_s));  // unvaried: the fault lasts
    if (f.component == boomerang::rig::FaultComponent::kMotor) {
      CHECK(f.motor == t.values["fault_motor"].get<double>());
    }
  }
  CHECK(kinds.size() == 52);  // every kind of the list drawn in 400 trials
}

TEST_CASE("A fault kind the table does not have is refused, naming the item") {
  const std::string kFaults = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/trials_faults_autzen.yaml";
  try {
    boomerang::tools::trials::LoadTrialsParams(kFaults, {"trials.vary.fault={list: [gyro.bias, gyro.fog]}"});
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("trials.vary.fault.list"));
    CHECK_THAT(e.what(), Catch::Contains("'gyro.fog' is not a fault"));
  }
  CHECK_THROWS_AS(boomerang::tools::trials::LoadTrialsParams(kFaults, {"trials.vary.fault={range: [0, 1]}"}),
                  ConfigError);
  CHECK_THROWS_AS(boomerang::tools::trials::LoadTrialsParams(kFaults, {"trials.vary.fault_axis={list: [w]}"}),
                  ConfigError);
}

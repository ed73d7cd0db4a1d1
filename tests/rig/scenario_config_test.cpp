#include "rig/config/scenario_config.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

using boomerang::rig::ConfigError;
using boomerang::rig::LoadScenario;

namespace {
const std::string kHover = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/hover.yaml";

// Writes `text` to a scenario file next to the real ones (so relative airframe paths work).
std::string WriteScenario(const std::string& name, const std::string& text) {
  const std::string path = std::string(BOOMERANG_SOURCE_DIR) + "/build-test-scenarios/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenario(path, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("The shipped scenarios load", "[scenario]") {
  for (const char* name : {"hover", "ptp_step", "jammer_loiter"}) {
    const auto s = LoadScenario(std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml");
    CHECK(s.name == name);
    CHECK(s.airframe.mass_kg == Approx(1.38));
    CHECK(s.nav.gains.stabiliser.hover_power == Approx(0.7070).margin(1e-3));
    CHECK(s.sensors.barometer.ground_altitude_m == s.environment.ground_altitude_m);
  }
}

TEST_CASE("Overrides reach the Params", "[scenario]") {
  const auto s =
      LoadScenario(kHover, {"environment.wind.speed_mps=7.5", "control.profile=paper", "airframe.mass_kg=1.5"});
  CHECK(s.environment.wind.speed_mps == 7.5);
  CHECK(s.gain_profile == "paper");
  CHECK(s.nav.gains.name == "paper");
  CHECK(s.airframe.mass_kg == 1.5);
}

TEST_CASE("Scenario errors name the file, the line and the key", "[scenario]") {
  SECTION("unknown key") {
    const auto path = WriteScenario("unknown.yaml", "duration_s: 10\nenvironment:\n  wind: {speed_mps: 1, gusty: 3}\n");
    CHECK(ErrorOf(path) == path + ":3: key 'environment.wind.gusty': unknown key");
  }
  SECTION("unknown key from --set") {
    CHECK(ErrorOf(kHover, {"no_such_key_q=1"}) == "--set: key 'no_such_key_q': unknown key");
  }
  SECTION("negative mass") {
    CHECK_THAT(ErrorOf(kHover, {"airframe.mass_kg=-1"}),
               Catch::Contains("key 'airframe.mass_kg': value -1 out of range: must be > 0"));
  }
  SECTION("negative mass in an airframe file") {
    const auto dir = std::string(BOOMERANG_SOURCE_DIR) + "/build-test-scenarios/";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "heavy.yaml") << "mass_kg: -2\n";
    const auto path = WriteScenario("neg_mass.yaml", "airframe: heavy.yaml\n");
    CHECK(ErrorOf(path) == dir + "heavy.yaml:1: key 'mass_kg': value -2 out of range: must be > 0");
  }
  SECTION("a rate that does not divide the physics rate") {
    const auto path = WriteScenario("rate.yaml", "duration_s: 10\nsensors:\n  imu:\n    rate_hz: 300\n");
    CHECK(
        ErrorOf(path) ==
        path +
            ":4: key 'sensors.imu.rate_hz': sensors.imu.rate_hz rate 300 Hz does not divide the physics rate 1000 Hz");
  }
  SECTION("wrong type") {
    const auto path = WriteScenario("type.yaml", "duration_s: long\n");
    CHECK(ErrorOf(path) == path + ":1: key 'duration_s': expected a number, got 'long'");
  }
  SECTION("broken YAML") {
    const auto path = WriteScenario("broken.yaml", "duration_s: 10\nmission: {route: [\n");
    CHECK_THAT(ErrorOf(path), Catch::StartsWith(path + ":") && Catch::Contains("YAML syntax error"));
  }
  SECTION("missing file") { CHECK(ErrorOf("/no/such/scenario.yaml") == "/no/such/scenario.yaml: cannot open file"); }
  SECTION("missing airframe file") {
    const auto path = WriteScenario("no_airframe.yaml", "airframe: {file: nowhere.yaml}\n");
    CHECK_THAT(ErrorOf(path), Catch::EndsWith("nowhere.yaml: cannot open file"));
  }
  SECTION("unknown gain profile") {
    CHECK_THAT(ErrorOf(kHover, {"control.profile=fancy"}),
               Catch::Contains("key 'control.profile': 'fancy' is not one of"));
  }
  SECTION("a waypoint without a position") {
    const auto path = WriteScenario("wp.yaml", "mission:\n  route:\n    - {hold_s: 3}\n");
    CHECK(ErrorOf(path) == path + ":3: key 'mission.route[0].position_m': a waypoint needs position_m: [x, y, height]");
  }
}

TEST_CASE("Sensor noise and bias scales multiply every noise and every bias figure", "[scenario]") {
  const auto base = LoadScenario(kHover);
  const auto s = LoadScenario(kHover, {"sensors.noise_scale=2", "sensors.bias_scale=0.5"});
  CHECK(s.sensors.imu.gyro_noise_density == 2 * base.sensors.imu.gyro_noise_density);
  CHECK(s.sensors.imu.accel_noise_density == 2 * base.sensors.imu.accel_noise_density);
  CHECK(s.sensors.magnetometer.noise_sigma_T == 2 * base.sensors.magnetometer.noise_sigma_T);
  CHECK(s.sensors.barometer.noise_sigma_pa == 2 * base.sensors.barometer.noise_sigma_pa);
  CHECK(s.sensors.gps.horizontal_white_sigma_m == 2 * base.sensors.gps.horizontal_white_sigma_m);
  CHECK(s.sensors.imu.gyro_bias_rw_density == 0.5 * base.sensors.imu.gyro_bias_rw_density);
  CHECK(s.sensors.imu.accel_bias_initial_sigma == 0.5 * base.sensors.imu.accel_bias_initial_sigma);
  CHECK(s.sensors.barometer.bias_rw_density == 0.5 * base.sensors.barometer.bias_rw_density);
  CHECK(s.sensors.gps.horizontal_gm_sigma_m == 0.5 * base.sensors.gps.horizontal_gm_sigma_m);
  CHECK_THAT(ErrorOf(kHover, {"sensors.noise_scale=-1"}), Catch::Contains("sensors.noise_scale"));
}

TEST_CASE("The jammer's switch-on distance is measured from home, the trials section is skipped", "[scenario]") {
  const auto s = LoadScenario(kHover, {"home.position_m=[12, -3]", "jammer.switch_on_distance_m=40",
                                       "trials={vary: {wind_speed_mps: {range: [0, 1]}}}"});
  CHECK(s.jammer.switch_on_distance_m == 40.0);
  CHECK(s.jammer.switch_on_origin_W == Eigen::Vector2d(12, -3));
  CHECK_THAT(ErrorOf(kHover, {"camera.calibration_error.principal_point_px=[1]"}),
             Catch::Contains("camera.calibration_error.principal_point_px"));
}

TEST_CASE("Faults: a list of checked mappings, the blackout is the camera's off fault", "[scenario]") {
  const auto s = LoadScenario(kHover, {"faults=[{component: gyro, type: bias, start_s: 10, severity: 0.5, axis: z}, "
                                       "{component: motor, type: thrust_loss, motor: 3, thrust_loss: 0.2, "
                                       "duration_s: 4, name: weak rear}]"});
  REQUIRE(s.faults.size() == 2);
  CHECK(s.faults[0].component == boomerang::rig::FaultComponent::kGyro);
  CHECK(s.faults[0].type == boomerang::rig::FaultType::kBias);
  CHECK(s.faults[0].axis == boomerang::rig::FaultAxis::kZ);
  CHECK(s.faults[0].start_s == 10.0);
  CHECK(std::isinf(s.faults[0].duration_s));
  CHECK(s.faults[1].motor == 3);
  CHECK(*s.faults[1].thrust_loss == 0.2);
  CHECK(s.faults[1].name == "weak rear");
  CHECK_FALSE(s.faults[0].sigma.has_value());

  // camera.blackout is one more camera off fault, after the list's own.
  const std::string autzen = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/return_home_autzen.yaml";
  const auto dark = LoadScenario(autzen, {"faults=[{component: baro, type: noise, start_s: 5}]",
                                          "camera.blackout.start_s=128", "camera.blackout.duration_s=5"});
  REQUIRE(dark.faults.size() == 2);
  CHECK(dark.faults[0].component == boomerang::rig::FaultComponent::kBaro);
  CHECK(dark.faults[1].component == boomerang::rig::FaultComponent::kCamera);
  CHECK(dark.faults[1].type == boomerang::rig::FaultType::kOff);
  CHECK(dark.faults[1].start_s == 128.0);
  CHECK(dark.faults[1].duration_s == 5.0);
  CHECK(LoadScenario(autzen).faults.empty());  // no blackout (duration 0), no fault
}

TEST_CASE("Faults: each wrong fault names its item and key", "[scenario]") {
  auto error = [](const std::string& faults) { return ErrorOf(kHover, {"faults=" + faults}); };
  CHECK_THAT(error("[{type: off}]"), Catch::Contains("faults[0].component"));
  CHECK_THAT(error("[{component: gyro}]"), Catch::Contains("faults[0].type"));
  CHECK_THAT(error("[{component: gyro, type: fog}]"), Catch::Contains("this component has no such fault"));
  CHECK_THAT(error("[{component: gyro, type: bias}, {component: baro, type: noise, bias: 3}]"),
             Catch::Contains("'faults[1].bias': only a bias fault takes it"));
  CHECK_THAT(error("[{component: baro, type: bias, severity: 1.5}]"), Catch::Contains("faults[0].severity"));
  CHECK_THAT(error("[{component: motor, type: off, motor: 4}]"), Catch::Contains("faults[0].motor"));
  CHECK_THAT(error("[{component: baro, type: off, axis: x}]"), Catch::Contains("faults[0].axis"));
  CHECK_THAT(error("[{component: link, type: off}]"), Catch::Contains("needs the two computers"));
  CHECK_THAT(error("[{component: camera, type: dark}]"), Catch::Contains("needs the camera"));
  CHECK_THAT(error("[{component: gyro, type: bias, sevrity: 1}]"), Catch::Contains("faults[0].sevrity"));
}

// The gamepad (rig/pilot/gamepad.h): the Linux joystick interface's records, the pad's
// mapping, and a flight flown from a stream of its events that replays bit for bit from
// the timeline it wrote. No gamepad exists on the build machines: the stream is built
// here in js_event's documented layout (linux/joystick.h; the kernel's joystick-api.rst:
// init events for every axis and button on open, then events with millisecond stamps),
// and played through the same reader a recorded file goes through.
#include "rig/pilot/gamepad.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rig/base/bad_input.h"
#include "rig/config/scenario_config.h"
#include "rig/trial.h"

using namespace boomerang;
using msgs::ManualMode;

namespace {
rig::JsEvent Axis(std::uint32_t ms, int number, int value, bool init = false) {
  return {ms, static_cast<std::int16_t>(value), static_cast<std::uint8_t>(rig::kJsAxis | (init ? rig::kJsInit : 0)),
          static_cast<std::uint8_t>(number)};
}
rig::JsEvent Button(std::uint32_t ms, int number, bool pressed, bool init = false) {
  return {ms, static_cast<std::int16_t>(pressed ? 1 : 0),
          static_cast<std::uint8_t>(rig::kJsButton | (init ? rig::kJsInit : 0)), static_cast<std::uint8_t>(number)};
}

std::string TempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }
}  // namespace

TEST_CASE("Gamepad: js_event records decode and encode, a partial record is left out", "[pilot][gamepad]") {
  const std::vector<rig::JsEvent> events = {Axis(123456, 4, -32767), Button(123460, 3, true), Axis(7, 0, 32767, true)};
  std::string bytes = rig::EncodeJsEvents(events);
  REQUIRE(bytes.size() == 24);
  bytes += "abc";  // a record cut short
  const auto back = rig::DecodeJsEvents(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  REQUIRE(back.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(back[i].time_ms == events[i].time_ms);
    CHECK(back[i].value == events[i].value);
    CHECK(back[i].type == events[i].type);
    CHECK(back[i].number == events[i].number);
  }
}

TEST_CASE("Gamepad: Mode 2 sticks (y axes inverted), buttons select the mode, Y the return switch",
          "[pilot][gamepad]") {
  rig::Gamepad pad;
  CHECK(pad.Frame().mode == ManualMode::kAltitude);  // before any press
  pad.Apply(Axis(0, 3, 16384));                      // right stick right: roll right
  pad.Apply(Axis(0, 4, -32767));                     // right stick up: forward
  pad.Apply(Axis(0, 0, -32768));                     // left stick left: yaw left (counter-clockwise)
  pad.Apply(Axis(0, 1, -32767));                     // left stick up: climb
  const msgs::RcFrame f = pad.Frame();
  CHECK(f.roll == Approx(0.5).margin(1e-4));
  CHECK(f.pitch == 1.0);
  CHECK(f.yaw == -1.0);
  CHECK(f.throttle == 1.0);
  pad.Apply(Button(0, 1, true));
  CHECK(pad.Frame().mode == ManualMode::kPosition);
  pad.Apply(Button(0, 1, false));  // released: the mode stays
  CHECK(pad.Frame().mode == ManualMode::kPosition);
  pad.Apply(Button(0, 2, true));
  CHECK(pad.Frame().mode == ManualMode::kStabilized);
  CHECK_FALSE(pad.Frame().return_home_switch);
  pad.Apply(Button(0, 3, true));
  CHECK(pad.Frame().return_home_switch);
}

TEST_CASE("Gamepad: a flight from a stream of pad events lands home and replays bit for bit from its pilot.csv",
          "[pilot][gamepad]") {
  // On open: every axis centred, every button up (init events, stamped with the driver's
  // clock); then the session, 40 s after the driver started counting.
  std::vector<rig::JsEvent> s;
  for (int a = 0; a < 6; ++a) s.push_back(Axis(1000, a, 0, true));
  for (int b = 0; b < 8; ++b) s.push_back(Button(1000, b, false, true));
  const std::uint32_t t0 = 40000;
  s.push_back(Button(t0, 0, true));  // A: altitude
  s.push_back(Button(t0 + 120, 0, false));
  for (int k = 0; k <= 10; ++k) s.push_back(Axis(t0 + 2000 + 30 * k, 1, -3276 * k));  // the thumb pushes up
  for (int k = 10; k >= 0; --k) s.push_back(Axis(t0 + 8000 + 30 * (10 - k), 1, -3276 * k));
  s.push_back(Button(t0 + 10000, 1, true));  // B: position
  s.push_back(Button(t0 + 10100, 1, false));
  for (int k = 0; k <= 6; ++k) s.push_back(Axis(t0 + 11000 + 40 * k, 4, -3000 * k));  // forward
  s.push_back(Axis(t0 + 21000, 4, -1200));                                            // nearly released...
  s.push_back(Axis(t0 + 21050, 4, 300));                                              // ...a thumb's overshoot
  s.push_back(Axis(t0 + 21100, 4, 0));
  s.push_back(Button(t0 + 45000, 3, true));  // Y: the return switch, GPS good
  s.push_back(Button(t0 + 45150, 3, false));
  const std::string stream = TempPath("boomerang_gamepad_stream.js");
  std::ofstream(stream, std::ios::binary) << rig::EncodeJsEvents(s);

  const std::string scenario = std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/manual_hover.yaml";
  const rig::Scenario no_script = rig::LoadScenario(scenario, {"pilot.timeline=''"});
  rig::TrialOptions options;
  auto pad = rig::GamepadPilot::Open(stream);
  CHECK_FALSE(pad->live());
  options.transmitter = std::shared_ptr<rig::GamepadPilot>(std::move(pad));
  auto* gamepad = static_cast<rig::GamepadPilot*>(options.transmitter.get());
  rig::Trial trial(no_script, 1, options);
  while (trial.Step()) {
  }
  const rig::TrialResult flown = trial.Finish();
  INFO(flown.outcome << ": " << flown.outcome_reason << ", home error " << flown.home_error_m);
  CHECK(flown.outcome == "landed");
  CHECK(flown.ending.kind == "home");
  bool climbed = false, switched = false;
  for (const rig::TrajectoryRow& r : flown.trajectory) climbed = climbed || r.z > 15.0;
  for (const msgs::MissionEvent& e : flown.events)
    switched = switched || e.reason.find("return switch") != std::string::npos;
  CHECK(climbed);
  CHECK(switched);
  // One row a frame (50 Hz), the modes as pressed.
  const std::vector<rig::StickRow>& rows = gamepad->flown();
  REQUIRE(rows.size() > 50 * 70);  // about 79 s
  CHECK(rows.front().mode == ManualMode::kAltitude);
  CHECK(rows[50 * 15].mode == ManualMode::kPosition);

  const std::string csv = TempPath("boomerang_gamepad_flown.csv");
  std::ofstream(csv) << rig::StickTimeline::Format(rows);
  for (const char* interpolation : {"step", "linear"}) {
    const rig::Scenario replay =
        rig::LoadScenario(scenario, {"pilot.timeline=" + csv, std::string("pilot.interpolation=") + interpolation});
    CHECK(rig::Trial(replay, 1).Run().state_hash == flown.state_hash);
  }
  std::remove(stream.c_str());
  std::remove(csv.c_str());
}

TEST_CASE("Gamepad: a missing device or a stream that is not whole records is a clear error", "[pilot][gamepad]") {
  CHECK_THROWS_AS(rig::GamepadPilot::Open("/dev/input/js_no_such_pad"), BadInput);
  const std::string bad = TempPath("boomerang_gamepad_bad.js");
  std::ofstream(bad, std::ios::binary) << "0123456789";
  try {
    rig::GamepadPilot::Open(bad);
    FAIL("10 bytes taken for js_event records");
  } catch (const BadInput& e) {
    CHECK(std::string(e.what()).find("not a whole number of 8-byte js_event records") != std::string::npos);
  }
  std::remove(bad.c_str());
}

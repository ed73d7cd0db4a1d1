#include "rig/pilot/stick_timeline.h"

#include <catch2/catch.hpp>

#include "rig/base/bad_input.h"

using boomerang::BadInput;
using boomerang::msgs::ManualMode;
using boomerang::rig::StickInterpolation;
using boomerang::rig::StickTimeline;

namespace {
const char* kHeader = "t_ns,roll,pitch,yaw,throttle,mode,return\n";

std::string ErrorOf(const std::string& text) {
  try {
    StickTimeline::Parse(text, "sticks.csv");
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("Stick timeline: rows interpolate linearly or step, the mode and the switch are held", "[pilot]") {
  const StickTimeline tl = StickTimeline::Parse(std::string("# a take-off, then a turn\n") + kHeader +
                                                    "0,0,0,0,0,altitude,0\n"
                                                    "\n"
                                                    "1000000000,0.5,-1,0,0.25,altitude,0\n"
                                                    "3000000000,1,0,1,1,position,1\n",
                                                "sticks.csv");
  REQUIRE(tl.rows().size() == 3);
  CHECK(tl.end() == 3'000'000'000);
  const auto mid = tl.At(500'000'000, StickInterpolation::kLinear);
  CHECK(mid.roll == Approx(0.25));
  CHECK(mid.pitch == Approx(-0.5));
  CHECK(mid.throttle == Approx(0.125));
  CHECK(mid.mode == ManualMode::kAltitude);
  const auto step = tl.At(500'000'000, StickInterpolation::kStep);
  CHECK(step.roll == 0.0);
  // The mode and the switch change at their row, not before.
  CHECK(tl.At(2'999'999'999, StickInterpolation::kLinear).mode == ManualMode::kAltitude);
  CHECK_FALSE(tl.At(2'999'999'999, StickInterpolation::kLinear).return_home_switch);
  const auto last = tl.At(3'000'000'000, StickInterpolation::kLinear);
  CHECK(last.mode == ManualMode::kPosition);
  CHECK(last.return_home_switch);
  CHECK(last.yaw == 1.0);
  // Before the first row the first holds, after the last the last.
  CHECK(tl.At(-5, StickInterpolation::kLinear).roll == 0.0);
  CHECK(tl.At(9'000'000'000, StickInterpolation::kLinear).roll == 1.0);
}

TEST_CASE("Stick timeline: what Format writes, Parse reads back bit for bit", "[pilot]") {
  std::vector<boomerang::rig::StickRow> rows(2);
  rows[0].t = 20'000'000;
  rows[0].roll = 0.1 + 0.2;  // not a short decimal
  rows[0].mode = ManualMode::kPosition;
  rows[1].t = 40'000'000;
  rows[1].throttle = -1.0 / 3.0;
  rows[1].return_switch = true;
  const StickTimeline back = StickTimeline::Parse(StickTimeline::Format(rows), "recorded.csv");
  REQUIRE(back.rows().size() == 2);
  CHECK(back.rows()[0].roll == rows[0].roll);
  CHECK(back.rows()[1].throttle == rows[1].throttle);
  CHECK(back.rows()[0].mode == ManualMode::kPosition);
  CHECK(back.rows()[1].return_switch);
}

TEST_CASE("Stick timeline: each bad input names the file, the line and the column", "[pilot]") {
  CHECK_THAT(ErrorOf("t_ns,roll,pitch,yaw,mode,return\n0,0,0,0,altitude,0\n"),
             Catch::StartsWith("sticks.csv:1: column 'throttle': missing column"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,0,0,0,0,altitude,0\n0,0,0,0,0,altitude,0\n"),
             Catch::StartsWith("sticks.csv:3: column 't_ns': 0 is not after"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,0,1.5,0,0,altitude,0\n"),
             Catch::StartsWith("sticks.csv:2: column 'pitch': '1.5' is out of range"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,0,0,0,0,acro,0\n"),
             Catch::StartsWith("sticks.csv:2: column 'mode': unknown mode 'acro'"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,0,0,0,0,altitude,2\n"),
             Catch::StartsWith("sticks.csv:2: column 'return'"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,0,0,0,altitude,0\n"),
             Catch::StartsWith("sticks.csv:2: column 'return': 6 cells"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "1.5e9,0,0,0,0,altitude,0\n"), Catch::Contains("whole number"));
  CHECK_THAT(ErrorOf(std::string(kHeader) + "0,nan,0,0,0,altitude,0\n"), Catch::Contains("not a number"));
  CHECK_THAT(ErrorOf(kHeader), Catch::Contains("no rows"));
  CHECK_THAT(ErrorOf(""), Catch::Contains("no header"));
  try {
    StickTimeline::Load("/nonexistent/sticks.csv");
    FAIL("loaded a file that does not exist");
  } catch (const BadInput& e) {
    CHECK_THAT(e.what(), Catch::Contains("/nonexistent/sticks.csv"));
  }
}

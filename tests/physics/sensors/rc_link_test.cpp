#include "physics/sensors/rc_link.h"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "tests/physics/sensors/stats.h"

using boomerang::physics::RcLink;
using boomerang::physics::RcLinkParams;
using boomerang::physics::Truth;
using boomerang::test::SampleTimeNs;

TEST_CASE("RC link is up unless jammed and holds the last switch while down", "[rc_link]") {
  const RcLinkParams p;
  REQUIRE(p.rate_hz == 50.0);
  RcLink rc(p);
  Truth truth;
  struct Step {
    bool jammed, switch_in, link_ok, switch_out;
  };
  const Step steps[] = {
      {false, false, true, false}, {false, true, true, true},    // the pilot asks for home
      {true, false, false, true},                                // jammed: the switch can no longer change
      {true, true, false, true},   {false, false, true, false},  // link back: the pilot's switch again
      {true, true, false, false},
  };
  int k = 0;
  for (const Step& s : steps) {
    truth.t = SampleTimeNs(k++, p.rate_hz);
    boomerang::msgs::RcFrame sent;
    sent.return_home_switch = s.switch_in;
    const auto frame = rc.Sample(truth, s.jammed, sent);
    CHECK(frame.t_sample == truth.t);
    CHECK(frame.link_ok == s.link_ok);
    CHECK(frame.return_home_switch == s.switch_out);
  }
}

TEST_CASE("RC link carries the sticks and the mode, centring the sticks and holding the mode while jammed",
          "[rc_link]") {
  RcLink rc(RcLinkParams{});
  Truth truth;
  boomerang::msgs::RcFrame sent;
  sent.roll = 0.5;
  sent.pitch = -0.25;
  sent.yaw = 0.75;
  sent.throttle = -1.0;
  sent.mode = boomerang::msgs::ManualMode::kPosition;
  const auto up = rc.Sample(truth, false, sent);
  CHECK(up.roll == 0.5);
  CHECK(up.pitch == -0.25);
  CHECK(up.yaw == 0.75);
  CHECK(up.throttle == -1.0);
  CHECK(up.mode == boomerang::msgs::ManualMode::kPosition);
  sent.mode = boomerang::msgs::ManualMode::kStabilized;  // flipped while the link is down: not heard
  const auto down = rc.Sample(truth, true, sent);
  CHECK_FALSE(down.link_ok);
  CHECK(down.roll == 0.0);
  CHECK(down.pitch == 0.0);
  CHECK(down.yaw == 0.0);
  CHECK(down.throttle == 0.0);
  CHECK(down.mode == boomerang::msgs::ManualMode::kPosition);
}

TEST_CASE("RC link rejects a non-positive rate", "[rc_link]") {
  RcLinkParams p;
  p.rate_hz = 0.0;
  CHECK_THROWS_AS(RcLink(p), boomerang::ParamError);
}

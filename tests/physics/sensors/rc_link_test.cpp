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
    const auto frame = rc.Sample(truth, s.jammed, s.switch_in);
    CHECK(frame.t_sample == truth.t);
    CHECK(frame.link_ok == s.link_ok);
    CHECK(frame.return_home_switch == s.switch_out);
  }
}

TEST_CASE("RC link rejects a non-positive rate", "[rc_link]") {
  RcLinkParams p;
  p.rate_hz = 0.0;
  CHECK_THROWS_AS(RcLink(p), boomerang::ParamError);
}

#include "physics/sensors/jammer.h"

#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>

using boomerang::msgs::FromSeconds;
using boomerang::physics::Jammer;
using boomerang::physics::JammerParams;

namespace {
JammerParams Placed() {
  JammerParams p;
  p.enabled = true;
  p.center_W = Eigen::Vector3d(100.0, -50.0, 7.0);
  p.radius_m = 30.0;
  return p;
}
}  // namespace

TEST_CASE("Jammer covers a vertical cylinder: horizontal distance <= radius at any height", "[jammer]") {
  const Jammer j(Placed());
  CHECK(j.IsJamming({100.0, -50.0, 0.0}, 0));
  CHECK(j.IsJamming({130.0, -50.0, 0.0}, 0));  // exactly on the edge
  CHECK_FALSE(j.IsJamming({130.001, -50.0, 0.0}, 0));
  CHECK(j.IsJamming({100.0 + 21.0, -50.0 - 21.0, 0.0}, 0));        // 29.7 m
  CHECK_FALSE(j.IsJamming({100.0 + 22.0, -50.0 - 22.0, 0.0}, 0));  // 31.1 m
  CHECK(j.IsJamming({100.0, -50.0, 5000.0}, 0));                   // height does not matter
  CHECK(j.IsJamming({100.0, -20.0, -3.0}, 0));
  CHECK_FALSE(j.IsJamming({0.0, 0.0, 7.0}, 0));
}

TEST_CASE("Jammer acts only in its time window from start inclusive to end exclusive", "[jammer]") {
  JammerParams p = Placed();
  p.start_time_s = 10.0;
  p.end_time_s = 20.5;
  const Jammer j(p);
  const Eigen::Vector3d inside(100.0, -50.0, 30.0);
  CHECK_FALSE(j.IsJamming(inside, 0));
  CHECK_FALSE(j.IsJamming(inside, FromSeconds(10.0) - 1));
  CHECK(j.IsJamming(inside, FromSeconds(10.0)));
  CHECK(j.IsJamming(inside, FromSeconds(20.5) - 1));
  CHECK_FALSE(j.IsJamming(inside, FromSeconds(20.5)));
  // The default window never ends.
  const Jammer forever(Placed());
  CHECK(forever.IsJamming(inside, std::numeric_limits<std::int64_t>::max() - 1));
}

TEST_CASE("Jammer off or jamming only one of GPS and RC", "[jammer]") {
  JammerParams p = Placed();
  const Eigen::Vector3d inside(100.0, -50.0, 30.0);
  p.enabled = false;
  CHECK_FALSE(Jammer(p).IsJamming(inside, 0));
  CHECK_FALSE(Jammer(JammerParams{}).IsJamming(Eigen::Vector3d::Zero(), 0));  // off by default
  p.enabled = true;
  p.jams_rc = false;
  const Jammer gps_only(p);
  CHECK(gps_only.JamsGps(inside, 0));
  CHECK_FALSE(gps_only.JamsRc(inside, 0));
  p.jams_rc = true;
  p.jams_gps = false;
  const Jammer rc_only(p);
  CHECK_FALSE(rc_only.JamsGps(inside, 0));
  CHECK(rc_only.JamsRc(inside, 0));
  CHECK_FALSE(rc_only.JamsRc({0.0, 0.0, 0.0}, 0));
}

TEST_CASE("Jammer rejects out-of-range parameters", "[jammer]") {
  JammerParams p = Placed();
  p.radius_m = -1.0;
  CHECK_THROWS_AS(Jammer(p), boomerang::ParamError);
  p = Placed();
  p.start_time_s = 10.0;
  p.end_time_s = 5.0;
  CHECK_THROWS_AS(Jammer(p), boomerang::ParamError);
  p = Placed();
  p.start_time_s = -1.0;
  CHECK_THROWS_AS(Jammer(p), boomerang::ParamError);
}

TEST_CASE("Jammer with a switch-on distance stays off until the vehicle is that far out, then stays on", "[jammer]") {
  JammerParams p = Placed();
  p.radius_m = 5000.0;
  p.switch_on_distance_m = 500.0;
  p.switch_on_origin_W = Eigen::Vector2d(100.0, -50.0);
  p.start_time_s = 1.0;
  Jammer j(p);
  const Eigen::Vector3d near(100.0, 300.0, 50.0);  // 350 m from the origin
  const Eigen::Vector3d far(100.0, 460.0, 50.0);   // 510 m
  j.Observe(far, FromSeconds(0.5));                // before start_time_s: does not latch
  CHECK(j.switched_on_ns() == -1);
  j.Observe(near, FromSeconds(2.0));
  CHECK_FALSE(j.IsJamming(near, FromSeconds(2.0)));
  j.Observe(far, FromSeconds(3.0));
  CHECK(j.switched_on_ns() == FromSeconds(3.0));
  CHECK(j.IsJamming(far, FromSeconds(3.0)));
  CHECK_FALSE(j.IsJamming(far, FromSeconds(2.9)));  // not before it switched on
  j.Observe(near, FromSeconds(4.0));                // back near home: still on
  CHECK(j.IsJamming(near, FromSeconds(4.0)));
  CHECK(j.switched_on_ns() == FromSeconds(3.0));
  p.switch_on_distance_m = -1.0;
  CHECK_THROWS_AS(Jammer(p), boomerang::ParamError);
}

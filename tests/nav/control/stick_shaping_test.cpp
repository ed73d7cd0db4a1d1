#include "nav/control/stick_shaping.h"

#include <catch2/catch.hpp>

using boomerang::nav::ShapeStick;
using boomerang::nav::StickShapingParams;

TEST_CASE("Stick shaping: a deadband at the centre, full deflection kept, expo in between", "[control][sticks]") {
  StickShapingParams p;  // deadband 0.05, expo 0.3
  CHECK(ShapeStick(0.0, p) == 0.0);
  CHECK(ShapeStick(0.049, p) == 0.0);
  CHECK(ShapeStick(-0.05, p) == 0.0);
  CHECK(ShapeStick(1.0, p) == Approx(1.0));
  CHECK(ShapeStick(-1.0, p) == Approx(-1.0));
  CHECK(ShapeStick(2.0, p) == Approx(1.0));  // clamped
  // Half-way past the deadband: d = 0.5, 0.7 * 0.5 + 0.3 * 0.125.
  CHECK(ShapeStick(0.525, p) == Approx(0.3875));
  CHECK(ShapeStick(-0.525, p) == Approx(-0.3875));
  // Monotonic and odd.
  double last = -2.0;
  for (int i = -100; i <= 100; ++i) {
    const double v = ShapeStick(0.01 * i, p);
    REQUIRE(v >= last);
    REQUIRE(v == Approx(-ShapeStick(-0.01 * i, p)));
    last = v;
  }
  StickShapingParams linear;
  linear.deadband = 0.0;
  linear.expo = 0.0;
  CHECK(ShapeStick(0.37, linear) == Approx(0.37));
}

TEST_CASE("UnshapeStick inverts ShapeStick", "[control][manual]") {
  for (const boomerang::nav::StickShapingParams& p :
       {boomerang::nav::StickShapingParams{}, boomerang::nav::StickShapingParams{0.1, 0.0},
        boomerang::nav::StickShapingParams{0.0, 1.0}}) {
    for (double c = -1.0; c <= 1.0; c += 0.01) {
      const double v = boomerang::nav::UnshapeStick(c, p);
      CHECK(std::abs(v) <= 1.0);
      CHECK(boomerang::nav::ShapeStick(v, p) == Approx(c).margin(1e-12));
    }
    CHECK(boomerang::nav::UnshapeStick(0.0, p) == 0.0);
  }
}

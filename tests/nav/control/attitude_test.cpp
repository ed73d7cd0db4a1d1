#include "nav/control/attitude.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace boomerang::nav;
using Catch::Matchers::WithinAbs;

TEST_CASE("ZYX Euler round trip and FLU sign meaning", "[attitude]") {
  const EulerZyx e{0.3, -0.2, 2.5};
  const EulerZyx back = ToEulerZyx(FromEulerZyx(e));
  REQUIRE_THAT(back.roll, WithinAbs(e.roll, 1e-12));
  REQUIRE_THAT(back.pitch, WithinAbs(e.pitch, 1e-12));
  REQUIRE_THAT(back.yaw, WithinAbs(e.yaw, 1e-12));
  // Positive pitch puts the nose (+x_B) below the horizon.
  const Eigen::Vector3d nose = FromEulerZyx({0.0, 0.2, 0.0}) * Eigen::Vector3d::UnitX();
  REQUIRE(nose.z() < 0.0);
  // Positive roll puts the left side (+y_B) up.
  const Eigen::Vector3d left = FromEulerZyx({0.2, 0.0, 0.0}) * Eigen::Vector3d::UnitY();
  REQUIRE(left.z() > 0.0);
  REQUIRE_THAT(CosTilt(FromEulerZyx({0.3, 0.0, 1.0})), WithinAbs(std::cos(0.3), 1e-12));
}

TEST_CASE("WrapAngle maps into -pi..pi with pi included", "[attitude]") {
  REQUIRE_THAT(WrapAngle(3.0 * std::numbers::pi), WithinAbs(std::numbers::pi, 1e-12));
  REQUIRE_THAT(WrapAngle(-std::numbers::pi), WithinAbs(std::numbers::pi, 1e-12));
  REQUIRE_THAT(WrapAngle(2.0 * std::numbers::pi + 0.1), WithinAbs(0.1, 1e-12));
  REQUIRE_THAT(WrapAngle(-0.1), WithinAbs(-0.1, 1e-15));
}

TEST_CASE("WrapAngle's shortcut for angles already in range is bit-exact with the remainder", "[attitude]") {
  auto reference = [](double a) {
    double w = std::remainder(a, 2.0 * std::numbers::pi);
    if (w <= -std::numbers::pi) w += 2.0 * std::numbers::pi;
    return w;
  };
  const double pi = std::numbers::pi;
  for (double a : {0.0, -0.0, 1e-300, -1e-300, pi, -pi, std::nextafter(pi, 0.0), std::nextafter(pi, 4.0),
                   std::nextafter(-pi, 0.0), std::nextafter(-pi, -4.0), 3.0 * pi, -3.0 * pi, 7.5, -7.5, 1e6}) {
    INFO(a);
    REQUIRE(WrapAngle(a) == reference(a));
    REQUIRE(std::signbit(WrapAngle(a)) == std::signbit(reference(a)));
  }
  for (int i = -20000; i <= 20000; ++i) {
    const double a = i * 0.000987654321;
    REQUIRE(WrapAngle(a) == reference(a));
  }
}

TEST_CASE("YawZyx and ToEulerZyxAndCosTilt give the same bits as the full calls", "[attitude]") {
  for (int i = 0; i < 2000; ++i) {
    const EulerZyx e{std::sin(0.37 * i), 1.4 * std::sin(0.11 * i), 3.1 * std::cos(0.23 * i)};
    // Not quite unit, as an estimate may be: both paths normalise the same way.
    const Eigen::Quaterniond q(FromEulerZyx(e).coeffs() * (1.0 + 1e-9 * (i % 7)));
    const EulerZyx full = ToEulerZyx(q);
    const EulerTilt both = ToEulerZyxAndCosTilt(q);
    REQUIRE(YawZyx(q) == full.yaw);
    REQUIRE(both.euler.roll == full.roll);
    REQUIRE(both.euler.pitch == full.pitch);
    REQUIRE(both.euler.yaw == full.yaw);
    REQUIRE(both.cos_tilt == CosTilt(q));
  }
}

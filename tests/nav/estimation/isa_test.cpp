#include "nav/estimation/isa.h"

#include <catch2/catch.hpp>

namespace boomerang::nav::isa {
namespace {

TEST_CASE("ISA pressure matches the standard table", "[isa]") {
  CHECK(PressureFromAltitude(0.0) == 101325.0);
  CHECK(kExponent == Approx(5.255876).epsilon(1e-6));  // the one ISA exponent, the physics' too
  CHECK(PressureFromAltitude(1000.0) == Approx(89874.6).margin(0.5));
  CHECK(PressureFromAltitude(5000.0) == Approx(54019.9).margin(1.0));
  CHECK(PressureFromAltitude(11000.0) == Approx(22632.1).margin(1.0));
  CHECK(AltitudeFromPressure(101325.0) == 0.0);
  // Near the ground one pascal is about 8.3 cm.
  CHECK(AltitudeFromPressure(101324.0) == Approx(0.0832).margin(0.001));
}

TEST_CASE("ISA altitude and pressure round-trip", "[isa]") {
  for (double h = -500.0; h <= 11000.0; h += 250.0) {
    CHECK(AltitudeFromPressure(PressureFromAltitude(h)) == Approx(h).margin(1e-7));
  }
  for (double p = 25000.0; p <= 107000.0; p += 1000.0) {
    CHECK(PressureFromAltitude(AltitudeFromPressure(p)) == Approx(p).epsilon(1e-12));
  }
}

}  // namespace
}  // namespace boomerang::nav::isa

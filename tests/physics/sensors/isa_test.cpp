#include "physics/sensors/isa.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace boomerang::physics;

TEST_CASE("ISA pressure matches the standard atmosphere tables", "[isa]") {
  CHECK(IsaPressureAtGeopotential(0.0) == 101325.0);
  CHECK(IsaPressure(0.0) == 101325.0);
  // U.S. Standard Atmosphere 1976: 89 874.6 Pa at 1000 m geopotential, 89 876.3 Pa at
  // 1000 m geometric; 22 632.1 Pa at the tropopause; 5 474.9 Pa at 20 km geopotential.
  CHECK(IsaPressureAtGeopotential(1000.0) == Approx(89874.6).margin(0.05));
  CHECK(IsaPressure(1000.0) == Approx(89876.3).margin(0.05));
  CHECK(IsaPressureAtGeopotential(11000.0) == Approx(22632.1).margin(0.1));
  CHECK(IsaPressureAtGeopotential(20000.0) == Approx(5474.9).margin(0.1));
  // Below sea level the troposphere law goes on: 107 477.5 Pa at -500 m.
  CHECK(IsaPressureAtGeopotential(-500.0) == Approx(107477.5).margin(0.1));
  // The exponent g0·M/(R·L).
  CHECK(boomerang::isa::kTroposphereExponent == Approx(5.255876).epsilon(1e-6));
}

TEST_CASE("Geopotential and geometric altitude convert both ways", "[isa]") {
  CHECK(GeopotentialFromGeometric(1000.0) == Approx(999.8427).margin(1e-4));
  for (double z : {-500.0, 0.0, 130.0, 1000.0, 11000.0, 19000.0}) {
    CHECK(GeometricFromGeopotential(GeopotentialFromGeometric(z)) == Approx(z).margin(1e-9));
  }
}

TEST_CASE("ISA altitude from pressure round-trips within 1 mm", "[isa]") {
  double worst = 0.0;
  for (double z = -500.0; z <= 20000.0; z += 7.3) {
    worst = std::max(worst, std::abs(IsaAltitude(IsaPressure(z)) - z));
    worst = std::max(worst, std::abs(IsaGeopotentialFromPressure(IsaPressureAtGeopotential(z)) - z));
  }
  CHECK(worst < 1e-3);
  // Near the ground one pascal is about 8.4 m / 100 Pa: the barometer's whole-Pa output
  // resolves about 8 cm.
  const double dz_per_pa = IsaAltitude(IsaPressure(130.0) - 1.0) - 130.0;
  CHECK(dz_per_pa == Approx(0.084).margin(0.002));
}

#include "nav/estimation/baro_height.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "nav/estimation/isa.h"
#include "rig/base/rng.h"

namespace boomerang::nav {
namespace {

msgs::BaroSample Sample(double pressure_pa, msgs::TimeNs t) {
  msgs::BaroSample s;
  s.t_sample = t;
  s.pressure_pa = static_cast<std::uint32_t>(std::lround(pressure_pa));
  return s;
}

TEST_CASE("BaroHeight: the take-off reference gives height 0 on the ground", "[baro]") {
  // A field 400 m up on a low-pressure day: nothing about sea level matters.
  const double field_alt = isa::AltitudeFromPressure(96500.0);
  Rng rng = Rng::Stream(3, "baro");
  BaroHeight baro(20);
  msgs::TimeNs t = 0;
  for (int i = 0; i < 19; ++i) {
    CHECK_FALSE(baro.AddSample(Sample(96500.0 + rng.Normal(0.0, 2.0), t += 20'000'000)));
  }
  CHECK_FALSE(baro.has_reference());
  CHECK(baro.AddSample(Sample(96500.0 + rng.Normal(0.0, 2.0), t += 20'000'000)));
  REQUIRE(baro.has_reference());
  CHECK(baro.reference_pressure_pa() == Approx(96500.0).margin(1.5));

  double sum = 0.0;
  for (int i = 0; i < 200; ++i) {
    REQUIRE(baro.AddSample(Sample(96500.0 + rng.Normal(0.0, 2.0), t += 20'000'000)));
    sum += baro.height_m();
  }
  CHECK(std::abs(sum / 200.0) < 0.1);

  // Climb 25 m: the ISA difference gives height above take-off.
  REQUIRE(baro.AddSample(Sample(isa::PressureFromAltitude(field_alt + 25.0), t += 20'000'000)));
  CHECK(baro.height_m() == Approx(25.0).margin(0.15));

  // Re-arming forms a new reference from the next samples.
  baro.ResetReference();
  CHECK_FALSE(baro.has_reference());
  for (int i = 0; i < 20; ++i) baro.AddSample(Sample(96000.0, t += 20'000'000));
  CHECK(baro.reference_pressure_pa() == 96000.0);
  CHECK(baro.height_m() == 0.0);
}

TEST_CASE("BaroHeight ignores zero pressure before the reference", "[baro]") {
  BaroHeight baro(2);
  CHECK_FALSE(baro.AddSample(Sample(0.0, 1)));
  CHECK_FALSE(baro.AddSample(Sample(100000.0, 2)));
  CHECK(baro.AddSample(Sample(100002.0, 3)));
  CHECK(baro.reference_pressure_pa() == 100001.0);
}

}  // namespace
}  // namespace boomerang::nav

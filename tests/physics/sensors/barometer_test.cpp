#include "physics/sensors/barometer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "physics/sensors/isa.h"
#include "tests/physics/sensors/stats.h"

using boomerang::Rng;
using boomerang::physics::Barometer;
using boomerang::physics::BarometerParams;
using boomerang::physics::IsaPressure;
using boomerang::physics::Truth;
using boomerang::test::RunningStats;
using boomerang::test::SampleTimeNs;

namespace {
Truth AtHeight(double z) {
  Truth truth;
  truth.p_WB = Eigen::Vector3d(12.0, -40.0, z);
  return truth;
}
}  // namespace

TEST_CASE("Barometer without noise reads ISA pressure at ground altitude + z rounded to Pa", "[barometer]") {
  BarometerParams p;
  p.ground_altitude_m = 130.0;
  p.noise_sigma_pa = 0.0;
  p.bias_rw_density = 0.0;
  Barometer baro(p, Rng::Stream(1, "barometer"));
  for (double z : {0.0, 0.5, 10.0, 100.0, 400.0}) {
    const auto s = baro.Sample(AtHeight(z));
    CHECK(s.pressure_pa == static_cast<std::uint32_t>(std::lround(IsaPressure(130.0 + z))));
  }
  // Eugene's 130 m: 99 773 Pa.
  CHECK(baro.Sample(AtHeight(0.0)).pressure_pa == 99773u);
  // A constant offset shifts the reading.
  p.offset_pa = -150.0;
  Barometer offset(p, Rng::Stream(1, "barometer"));
  CHECK(offset.Sample(AtHeight(0.0)).pressure_pa == 99623u);
  CHECK(offset.bias_pa() == -150.0);
}

TEST_CASE("Barometer noise: sigma plus the whole-Pa quantisation", "[barometer]") {
  BarometerParams p;
  p.ground_altitude_m = 130.0;
  p.bias_rw_density = 0.0;
  Barometer baro(p, Rng::Stream(2, "barometer"));
  // A height whose true pressure lies between two integers, so rounding does not hide a bias.
  const Truth truth = AtHeight(3.33);
  const double p_true = IsaPressure(130.0 + 3.33);
  REQUIRE(std::abs(p_true - std::round(p_true)) > 0.3);
  RunningStats err;
  for (int k = 0; k < 100000; ++k) {
    Truth t = truth;
    t.t = SampleTimeNs(k, p.rate_hz);
    const auto s = baro.Sample(t);
    REQUIRE(s.t_sample == t.t);
    err.Add(static_cast<double>(s.pressure_pa) - p_true);
  }
  // Rounding adds a uniform error of variance 1/12 Pa^2 (Sheppard's correction; sigma = 1.2 Pa
  // is well above the 0.5 Pa where it stops holding).
  const double expected_std = std::sqrt(p.noise_sigma_pa * p.noise_sigma_pa + 1.0 / 12.0);
  CHECK(std::abs(err.mean()) < 0.02 * p.noise_sigma_pa);
  CHECK(err.stddev() == Approx(expected_std).epsilon(0.05));
  // And it is not merely the noiseless rounding: a zero-sigma part has std 0.
  CHECK(err.stddev() > 1.1);
}

TEST_CASE("Barometer drift random-walks like sqrt(t)", "[barometer]") {
  BarometerParams p;
  p.noise_sigma_pa = 0.0;
  const int streams = 3000;
  const int n1 = 250, n2 = 1000;  // 5 s and 20 s at 50 Hz
  RunningStats d1, d2;
  for (int s = 0; s < streams; ++s) {
    Barometer baro(p, Rng::Stream(static_cast<std::uint64_t>(s), "barometer"));
    REQUIRE(baro.bias_pa() == 0.0);
    for (int k = 1; k <= n2; ++k) {
      baro.Sample(AtHeight(0.0));
      if (k == n1) d1.Add(baro.bias_pa());
    }
    d2.Add(baro.bias_pa());
  }
  CHECK(d1.stddev() == Approx(p.bias_rw_density * std::sqrt(n1 / p.rate_hz)).epsilon(0.05));
  CHECK(d2.stddev() == Approx(p.bias_rw_density * std::sqrt(n2 / p.rate_hz)).epsilon(0.05));
  CHECK(d2.stddev() / d1.stddev() == Approx(2.0).epsilon(0.05));
  CHECK(std::abs(d2.mean()) < 0.1 * d2.stddev());
}

TEST_CASE("Barometer determinism: same seed identical and other seed different", "[barometer][determinism]") {
  const BarometerParams p;
  Barometer a(p, Rng::Stream(9, "barometer"));
  Barometer b(p, Rng::Stream(9, "barometer"));
  Barometer c(p, Rng::Stream(10, "barometer"));
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    const auto sa = a.Sample(AtHeight(50.0));
    REQUIRE(sa.pressure_pa == b.Sample(AtHeight(50.0)).pressure_pa);
    if (sa.pressure_pa != c.Sample(AtHeight(50.0)).pressure_pa) ++differing;
  }
  CHECK(a.bias_pa() == b.bias_pa());
  CHECK(differing > 500);
}

TEST_CASE("Barometer rejects out-of-range parameters", "[barometer]") {
  BarometerParams p;
  p.noise_sigma_pa = -1.0;
  CHECK_THROWS_AS(Barometer(p, Rng(1)), boomerang::ParamError);
  p = BarometerParams{};
  p.ground_altitude_m = 20000.0;
  CHECK_THROWS_AS(Barometer(p, Rng(1)), boomerang::ParamError);
}

#include "physics/dryden_turbulence.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

using namespace boomerang::physics;
using boomerang::Rng;

TEST_CASE("Dryden: MIL-F-8785C low-altitude scales", "[physics][dryden]") {
  // 100 ft: s = 0.177 + 0.0823 = 0.2593.
  const DrydenScales d = LowAltitudeDrydenScales(30.48, 10.0);
  CHECK(d.sigma_w_mps == Approx(1.0));
  CHECK(d.sigma_u_mps == Approx(1.0 / std::pow(0.2593, 0.4)));
  CHECK(d.sigma_v_mps == d.sigma_u_mps);
  CHECK(d.length_w_m == Approx(30.48));
  CHECK(d.length_u_m == Approx(100.0 / std::pow(0.2593, 1.2) * 0.3048));
  CHECK(d.length_v_m == d.length_u_m);
  // Below 10 ft the height is clamped to 10 ft; above 1000 ft to 1000 ft.
  const DrydenScales low = LowAltitudeDrydenScales(0.5, 10.0);
  CHECK(low.length_w_m == Approx(3.048));
  CHECK(low.sigma_u_mps == Approx(1.0 / std::pow(0.177 + 0.00823, 0.4)));
  CHECK(LowAltitudeDrydenScales(1000.0, 10.0).length_w_m == Approx(304.8));
  // At 1000 ft the horizontal and vertical intensities meet (s = 1).
  CHECK(LowAltitudeDrydenScales(304.8, 10.0).sigma_u_mps == Approx(1.0));
}

namespace {
struct Stats {
  double std_dev;
  double autocorr_at_lag;
};

// Standard deviation and normalised autocorrelation at `lag` of component `c`.
Stats Measure(DrydenTurbulence& turbulence, double height_m, double airspeed_mps, int steps, int c, int lag) {
  std::vector<double> x(steps);
  for (int k = 0; k < steps; ++k) {
    turbulence.Step(height_m, airspeed_mps);
    x[k] = turbulence.gust_uvw()[c];
  }
  double sum = 0.0, sum2 = 0.0, cross = 0.0;
  for (int k = 0; k < steps; ++k) {
    sum += x[k];
    sum2 += x[k] * x[k];
  }
  const double mean = sum / steps;
  const double var = sum2 / steps - mean * mean;
  for (int k = lag; k < steps; ++k) cross += (x[k] - mean) * (x[k - lag] - mean);
  return {std::sqrt(var), cross / (steps - lag) / var};
}
}  // namespace

TEST_CASE("Dryden: stationary std matches sigma and correlation time matches L/V", "[physics][dryden]") {
  TurbulenceParams params;
  params.enabled = true;
  params.w20_mps = 8.0;
  const double dt = 0.01, height = 3.048, airspeed = 10.0;  // 10 ft: short scale lengths
  const DrydenScales d = LowAltitudeDrydenScales(height, params.w20_mps);
  const double sigma[3] = {d.sigma_u_mps, d.sigma_v_mps, d.sigma_w_mps};
  const double length[3] = {d.length_u_m, d.length_v_m, d.length_w_m};
  const int steps = 2'000'000;  // 20 000 s: thousands of correlation times of u
  for (int c = 0; c < 3; ++c) {
    DrydenTurbulence turbulence(params, dt, 30.0, Rng::Stream(7, "turbulence"));
    const int lag = static_cast<int>(std::lround(length[c] / airspeed / dt));  // one tau
    const Stats s = Measure(turbulence, height, airspeed, steps, c, lag);
    INFO("component " << c << " sigma " << sigma[c] << " tau " << length[c] / airspeed);
    CHECK(s.std_dev == Approx(sigma[c]).epsilon(0.05));
    // exp(-V tau / L) at the lag nearest tau.
    CHECK(s.autocorr_at_lag == Approx(std::exp(-lag * dt * airspeed / length[c])).margin(0.03));
  }
}

TEST_CASE("Dryden: gust axes follow the mean wind and the filter is deterministic", "[physics][dryden]") {
  TurbulenceParams params;
  params.enabled = true;
  params.w20_mps = 10.0;
  DrydenTurbulence a(params, 0.001, 90.0, Rng::Stream(1, "t"));  // from the east: downwind is west
  DrydenTurbulence b(params, 0.001, 90.0, Rng::Stream(1, "t"));
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d ga = a.Step(20.0, 5.0);
    const Eigen::Vector3d gb = b.Step(20.0, 5.0);
    REQUIRE(ga == gb);
    // u points west, v (left of downwind) south, w up.
    REQUIRE(ga.x() == Approx(-a.gust_uvw().x()).margin(1e-12));
    REQUIRE(ga.y() == Approx(-a.gust_uvw().y()).margin(1e-12));
    REQUIRE(ga.z() == a.gust_uvw().z());
  }
  // No wind at 20 ft, no turbulence.
  params.w20_mps = 0.0;
  DrydenTurbulence calm(params, 0.001, 0.0, Rng::Stream(1, "t"));
  CHECK(calm.Step(20.0, 5.0).norm() == 0.0);
}

TEST_CASE("Dryden: height and airspeed are read only on refresh steps", "[physics][dryden]") {
  // World skips the airspeed's square root on the other steps: what it passes there must
  // not matter, and refresh_due must say exactly when it does.
  TurbulenceParams params;
  params.enabled = true;
  params.w20_mps = 8.0;
  params.refresh_period_s = 0.01;
  DrydenTurbulence a(params, 0.001, 250.0, Rng::Stream(4, "t"));
  DrydenTurbulence b(params, 0.001, 250.0, Rng::Stream(4, "t"));
  int refreshes = 0;
  for (int k = 0; k < 3000; ++k) {
    const double h = 5.0 + 0.01 * k, v = 2.0 + std::sin(0.003 * k);
    const bool due = b.refresh_due();
    REQUIRE(due == (k % 10 == 0));
    refreshes += due;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(a.Step(h, v) == b.Step(due ? h : nan, due ? v : nan));
  }
  CHECK(refreshes == 300);
}

#include "physics/sensors/gps.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "physics/sensors/jammer.h"
#include "tests/physics/sensors/stats.h"

using boomerang::Rng;
using boomerang::msgs::TimeNs;
using boomerang::physics::Gps;
using boomerang::physics::GpsParams;
using boomerang::physics::Jammer;
using boomerang::physics::JammerParams;
using boomerang::physics::Truth;
using boomerang::test::RunningStats;
using boomerang::test::SampleTimeNs;

namespace {
Truth Hovering() {
  Truth truth;
  truth.p_WB = Eigen::Vector3d(150.0, -75.0, 40.0);
  truth.v_WB = Eigen::Vector3d(1.0, 2.0, -0.5);
  return truth;
}
}  // namespace

TEST_CASE("GPS gives 10 Hz fixes stamped at the measurement and reports its latency", "[gps]") {
  const GpsParams p;
  REQUIRE(p.rate_hz == 10.0);
  Gps gps(p, Rng::Stream(1, "gps"));
  CHECK(gps.latency_ns() == 50'000'000);
  // Drive it as the rig does: a 1 kHz physics clock, the GPS due every 1000/rate ticks.
  const int period_ticks = static_cast<int>(1000.0 / p.rate_hz);
  REQUIRE(1000 % period_ticks == 0);
  std::vector<TimeNs> stamps;
  Truth truth = Hovering();
  for (int tick = 0; tick < 10000; ++tick) {
    truth.t = static_cast<TimeNs>(tick) * 1'000'000;
    if (tick % period_ticks != 0) continue;
    const auto fix = gps.Sample(truth, false);
    REQUIRE(fix.has_fix);
    REQUIRE(fix.satellites == p.satellites);
    stamps.push_back(fix.t_sample);
  }
  REQUIRE(stamps.size() == 100);
  for (std::size_t i = 1; i < stamps.size(); ++i) CHECK(stamps[i] - stamps[i - 1] == 100'000'000);
}

TEST_CASE("GPS white position and velocity noise have the configured sigmas", "[gps]") {
  GpsParams p;
  p.horizontal_gm_sigma_m = 0.0;
  p.vertical_gm_sigma_m = 0.0;
  Gps gps(p, Rng::Stream(2, "gps"));
  Truth truth = Hovering();
  RunningStats pos[3], vel[3];
  for (int k = 0; k < 100000; ++k) {
    truth.t = SampleTimeNs(k, p.rate_hz);
    const auto fix = gps.Sample(truth, false);
    for (int i = 0; i < 3; ++i) {
      pos[i].Add(fix.p_W[i] - truth.p_WB[i]);
      vel[i].Add(fix.v_W[i] - truth.v_WB[i]);
    }
  }
  const double pos_sigma[3] = {p.horizontal_white_sigma_m, p.horizontal_white_sigma_m, p.vertical_white_sigma_m};
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(pos[i].mean()) < 0.02 * pos_sigma[i]);
    CHECK(pos[i].stddev() == Approx(pos_sigma[i]).epsilon(0.05));
    CHECK(std::abs(vel[i].mean()) < 0.02 * p.velocity_sigma_mps);
    CHECK(vel[i].stddev() == Approx(p.velocity_sigma_mps).epsilon(0.05));
  }
}

TEST_CASE("GPS correlated error has the stationary sigma and correlation time", "[gps]") {
  GpsParams p;
  p.horizontal_white_sigma_m = 0.0;
  p.vertical_white_sigma_m = 0.0;
  p.gm_time_constant_s = 0.5;  // short, so 1e5 fixes span 2e4 correlation times
  Gps gps(p, Rng::Stream(3, "gps"));
  Truth truth = Hovering();
  RunningStats err[3];
  double lag1 = 0.0;
  double prev_e = gps.correlated_error().x();
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    truth.t = SampleTimeNs(k, p.rate_hz);
    const auto fix = gps.Sample(truth, false);
    const Eigen::Vector3d e = fix.p_W - truth.p_WB;
    REQUIRE((e - gps.correlated_error()).norm() < 1e-12);
    for (int i = 0; i < 3; ++i) err[i].Add(e[i]);
    lag1 += e.x() * prev_e;
    prev_e = e.x();
  }
  CHECK(err[0].stddev() == Approx(p.horizontal_gm_sigma_m).epsilon(0.05));
  CHECK(err[1].stddev() == Approx(p.horizontal_gm_sigma_m).epsilon(0.05));
  CHECK(err[2].stddev() == Approx(p.vertical_gm_sigma_m).epsilon(0.05));
  const double rho1 = lag1 / n / (err[0].stddev() * err[0].stddev());
  CHECK(rho1 == Approx(std::exp(-1.0 / (p.rate_hz * p.gm_time_constant_s))).margin(0.02));
}

TEST_CASE("GPS defaults give the M8 2.5 m CEP stationary from the first fix", "[gps]") {
  const GpsParams p;
  Gps probe(p, Rng(0));
  CHECK(probe.horizontal_sigma_m() == Approx(std::hypot(0.7, 2.0)));
  std::vector<double> radial0, radial300;
  RunningStats up0;
  for (int s = 0; s < 3000; ++s) {
    Gps gps(p, Rng::Stream(static_cast<std::uint64_t>(s), "gps"));
    Truth truth = Hovering();
    for (int k = 0; k <= 300; ++k) {
      truth.t = SampleTimeNs(k, p.rate_hz);
      const auto fix = gps.Sample(truth, false);
      const Eigen::Vector3d e = fix.p_W - truth.p_WB;
      if (k == 0) {
        radial0.push_back(std::hypot(e.x(), e.y()));
        up0.Add(e.z());
        CHECK(fix.horizontal_accuracy_m == Approx(probe.horizontal_sigma_m()));
        CHECK(fix.vertical_accuracy_m == Approx(std::hypot(1.0, 3.0)));
      }
      if (k == 300) radial300.push_back(std::hypot(e.x(), e.y()));
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  CHECK(median(radial0) == Approx(2.5).epsilon(0.05));
  CHECK(median(radial300) == Approx(2.5).epsilon(0.05));
  CHECK(up0.stddev() == Approx(std::hypot(1.0, 3.0)).epsilon(0.05));
}

TEST_CASE("GPS has no fix inside the jammer and gets it back reacquisition_s after leaving", "[gps][jammer]") {
  const GpsParams p;  // reacquisition 2 s
  JammerParams jp;
  jp.enabled = true;
  jp.center_W = Eigen::Vector3d(200.0, 0.0, 0.0);
  jp.radius_m = 100.0;
  const Jammer jammer(jp);
  Gps gps(p, Rng::Stream(4, "gps"));
  // Fly east at 10 m/s: fix k is at x = k m, t = k/10 s. Jammed for x in [100, 300].
  Truth truth;
  truth.v_WB = Eigen::Vector3d(10.0, 0.0, 0.0);
  truth.p_WB.z() = 50.0;
  for (int k = 0; k < 400; ++k) {
    truth.t = SampleTimeNs(k, p.rate_hz);
    truth.p_WB.x() = k;
    const bool jammed = jammer.JamsGps(truth.p_WB, truth.t);
    REQUIRE(jammed == (k >= 100 && k <= 300));
    const auto fix = gps.Sample(truth, jammed);
    // First clear fix at k = 301 (t = 30.1 s); the fix returns 2 s later, at k = 321.
    const bool expect_fix = k < 100 || k >= 321;
    INFO("k = " << k);
    REQUIRE(fix.has_fix == expect_fix);
    REQUIRE(fix.t_sample == truth.t);
    if (!fix.has_fix) {
      REQUIRE(fix.p_W == Eigen::Vector3d::Zero());
      REQUIRE(fix.v_W == Eigen::Vector3d::Zero());
      REQUIRE(fix.horizontal_accuracy_m == 0.0);
      REQUIRE(fix.satellites == 0);
    } else {
      REQUIRE((fix.p_W - truth.p_WB).norm() < 20.0);
    }
  }
}

TEST_CASE("GPS: jamming again during reacquisition restarts the wait", "[gps]") {
  GpsParams p;
  p.reacquisition_s = 1.0;
  Gps gps(p, Rng::Stream(5, "gps"));
  Truth truth;
  // Jammed 0-0.9 s, clear 1.0-1.4 s, jammed 1.5-1.9 s, clear from 2.0 s: fix at 3.0 s.
  for (int k = 0; k < 40; ++k) {
    truth.t = SampleTimeNs(k, p.rate_hz);
    const bool jammed = k < 10 || (k >= 15 && k < 20);
    const auto fix = gps.Sample(truth, jammed);
    INFO("k = " << k);
    REQUIRE(fix.has_fix == (k >= 30));
  }
}

TEST_CASE("GPS determinism: same seed identical and other seed different and jamming never shifts the noise",
          "[gps][determinism]") {
  const GpsParams p;
  Gps a(p, Rng::Stream(7, "gps"));
  Gps b(p, Rng::Stream(7, "gps"));
  Gps c(p, Rng::Stream(8, "gps"));
  Gps jammed(p, Rng::Stream(7, "gps"));
  Truth truth = Hovering();
  for (int k = 0; k < 500; ++k) {
    truth.t = SampleTimeNs(k, p.rate_hz);
    const auto fa = a.Sample(truth, false);
    const auto fb = b.Sample(truth, false);
    const auto fc = c.Sample(truth, false);
    const auto fj = jammed.Sample(truth, k >= 100 && k < 200);
    REQUIRE(fa.p_W == fb.p_W);
    REQUIRE(fa.v_W == fb.v_W);
    REQUIRE(fa.p_W != fc.p_W);
    if (fj.has_fix) {
      REQUIRE(fj.p_W == fa.p_W);
      REQUIRE(fj.v_W == fa.v_W);
    }
  }
}

TEST_CASE("GPS rejects out-of-range parameters", "[gps]") {
  GpsParams p;
  p.gm_time_constant_s = 0.0;
  CHECK_THROWS_AS(Gps(p, Rng(1)), boomerang::ParamError);
  p = GpsParams{};
  p.satellites = 300;
  CHECK_THROWS_AS(Gps(p, Rng(1)), boomerang::ParamError);
  p = GpsParams{};
  p.reacquisition_s = -1.0;
  CHECK_THROWS_AS(Gps(p, Rng(1)), boomerang::ParamError);
}

#include "physics/sensors/imu.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "tests/physics/sensors/stats.h"

using boomerang::Rng;
using boomerang::physics::Imu;
using boomerang::physics::ImuParams;
using boomerang::physics::Truth;
using boomerang::test::RunningStats;
using boomerang::test::SampleTimeNs;

namespace {

constexpr double kG = 9.80665;
constexpr double kDegToRad = 0.017453292519943295;

// At rest and level: a = 0, so the ideal accelerometer reads R_BW·(a − g_W) = +g on z.
Truth RestingLevel() {
  Truth truth;
  const Eigen::Vector3d g_W(0.0, 0.0, -kG);
  truth.specific_force_B = truth.q_WB.toRotationMatrix().transpose() * (truth.a_WB - g_W);
  return truth;
}

ImuParams NoBias() {
  ImuParams p;
  p.accel_bias_rw_density = 0.0;
  p.accel_bias_initial_sigma = 0.0;
  p.gyro_bias_rw_density = 0.0;
  p.gyro_bias_initial_sigma = 0.0;
  return p;
}

}  // namespace

TEST_CASE("IMU white noise has sigma = density * sqrt(rate)", "[imu]") {
  const ImuParams params = NoBias();
  Imu imu(params, Rng::Stream(1, "imu"));
  const double accel_sigma = params.accel_noise_density * std::sqrt(params.rate_hz);
  const double gyro_sigma = params.gyro_noise_density * std::sqrt(params.rate_hz);
  REQUIRE(imu.accel_noise_sigma() == Approx(accel_sigma));
  // MPU-6000: 400 µg/√Hz at 1 kHz is 0.124 m/s^2 per sample; 0.005 °/s/√Hz is 2.76e-3 rad/s.
  REQUIRE(accel_sigma == Approx(0.12404).epsilon(1e-3));
  REQUIRE(gyro_sigma == Approx(2.7596e-3).epsilon(1e-3));

  Truth truth = RestingLevel();
  truth.w_WB_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  RunningStats accel[3], gyro[3];
  for (int k = 0; k < 100000; ++k) {
    truth.t = SampleTimeNs(k, params.rate_hz);
    const auto s = imu.Sample(truth);
    REQUIRE(s.t_sample == truth.t);
    for (int i = 0; i < 3; ++i) {
      accel[i].Add(s.specific_force_B[i] - truth.specific_force_B[i]);
      gyro[i].Add(s.w_WB_B[i] - truth.w_WB_B[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(accel[i].mean()) < 0.02 * accel_sigma);
    CHECK(std::abs(gyro[i].mean()) < 0.02 * gyro_sigma);
    CHECK(accel[i].stddev() == Approx(accel_sigma).epsilon(0.05));
    CHECK(gyro[i].stddev() == Approx(gyro_sigma).epsilon(0.05));
  }
}

TEST_CASE("IMU at rest and level reads +g on z and zero rates plus its biases", "[imu]") {
  const ImuParams params;  // defaults: biases on
  Imu imu(params, Rng::Stream(2, "imu"));
  Truth truth = RestingLevel();
  RunningStats accel[3], gyro[3], accel_unbiased[3], gyro_unbiased[3];
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    truth.t = SampleTimeNs(k, params.rate_hz);
    const auto s = imu.Sample(truth);
    for (int i = 0; i < 3; ++i) {
      accel[i].Add(s.specific_force_B[i]);
      gyro[i].Add(s.w_WB_B[i]);
      accel_unbiased[i].Add(s.specific_force_B[i] - imu.accel_bias()[i]);
      gyro_unbiased[i].Add(s.w_WB_B[i] - imu.gyro_bias()[i]);
    }
  }
  const Eigen::Vector3d expected_f(0.0, 0.0, kG);
  for (int i = 0; i < 3; ++i) {
    // Raw readings: within a few turn-on bias sigmas of the truth.
    CHECK(std::abs(accel[i].mean() - expected_f[i]) < 4.0 * params.accel_bias_initial_sigma);
    CHECK(std::abs(gyro[i].mean()) < 4.0 * params.gyro_bias_initial_sigma);
    // Less the exposed bias: the truth, to within the white noise's standard error.
    const double accel_se = imu.accel_noise_sigma() / std::sqrt(n);
    const double gyro_se = imu.gyro_noise_sigma() / std::sqrt(n);
    CHECK(std::abs(accel_unbiased[i].mean() - expected_f[i]) < 5.0 * accel_se);
    CHECK(std::abs(gyro_unbiased[i].mean()) < 5.0 * gyro_se);
  }
  // The biases are really there (not silently zero).
  CHECK(imu.accel_bias().norm() > 0.0);
  CHECK(imu.gyro_bias().norm() > 0.0);
}

TEST_CASE("IMU turn-on biases have the configured sigma and then random-walk like sqrt(t)", "[imu]") {
  ImuParams params;
  params.accel_noise_density = 0.0;
  params.gyro_noise_density = 0.0;
  const int streams = 2000;
  const int n1 = 100, n2 = 400;
  RunningStats accel0, gyro0, accel1, gyro1, accel2, gyro2;
  for (int s = 0; s < streams; ++s) {
    Imu imu(params, Rng::Stream(static_cast<std::uint64_t>(s), "imu"));
    const Eigen::Vector3d a0 = imu.accel_bias();
    const Eigen::Vector3d g0 = imu.gyro_bias();
    for (int i = 0; i < 3; ++i) {
      accel0.Add(a0[i]);
      gyro0.Add(g0[i]);
    }
    Truth truth = RestingLevel();
    for (int k = 1; k <= n2; ++k) {
      truth.t = SampleTimeNs(k, params.rate_hz);
      imu.Sample(truth);
      if (k == n1 || k == n2) {
        for (int i = 0; i < 3; ++i) {
          (k == n1 ? accel1 : accel2).Add(imu.accel_bias()[i] - a0[i]);
          (k == n1 ? gyro1 : gyro2).Add(imu.gyro_bias()[i] - g0[i]);
        }
      }
    }
  }
  CHECK(accel0.stddev() == Approx(params.accel_bias_initial_sigma).epsilon(0.05));
  CHECK(gyro0.stddev() == Approx(params.gyro_bias_initial_sigma).epsilon(0.05));
  // After N samples the walk has moved by rw_density * sqrt(N / rate).
  for (int n : {n1, n2}) {
    const double t = n / params.rate_hz;
    const RunningStats& a = n == n1 ? accel1 : accel2;
    const RunningStats& g = n == n1 ? gyro1 : gyro2;
    CHECK(std::abs(a.mean()) < 0.1 * params.accel_bias_rw_density * std::sqrt(t));
    CHECK(a.stddev() == Approx(params.accel_bias_rw_density * std::sqrt(t)).epsilon(0.05));
    CHECK(g.stddev() == Approx(params.gyro_bias_rw_density * std::sqrt(t)).epsilon(0.05));
  }
  // Four times the time, twice the spread.
  CHECK(accel2.stddev() / accel1.stddev() == Approx(2.0).epsilon(0.05));
  CHECK(gyro2.stddev() / gyro1.stddev() == Approx(2.0).epsilon(0.05));
}

TEST_CASE("IMU clips to its full-scale range and 0 disables clipping", "[imu]") {
  ImuParams params = NoBias();
  params.accel_noise_density = 0.0;
  params.gyro_noise_density = 0.0;
  Truth truth;
  truth.specific_force_B = Eigen::Vector3d(300.0, -300.0, 1.0);
  truth.w_WB_B = Eigen::Vector3d(50.0, -50.0, 1.0);

  Imu clipped(params, Rng::Stream(3, "imu"));
  const auto s = clipped.Sample(truth);
  CHECK(s.specific_force_B.x() == Approx(16.0 * kG));
  CHECK(s.specific_force_B.y() == Approx(-16.0 * kG));
  CHECK(s.specific_force_B.z() == Approx(1.0));
  CHECK(s.w_WB_B.x() == Approx(2000.0 * kDegToRad));
  CHECK(s.w_WB_B.y() == Approx(-2000.0 * kDegToRad));
  CHECK(s.w_WB_B.z() == Approx(1.0));
  CHECK(s.accel_clipped == 0b011);  // x and y read full scale, z did not

  params.accel_range = 0.0;
  params.gyro_range = 0.0;
  Imu unclipped(params, Rng::Stream(3, "imu"));
  const auto u = unclipped.Sample(truth);
  CHECK(u.specific_force_B.x() == Approx(300.0));
  CHECK(u.w_WB_B.y() == Approx(-50.0));
  CHECK(u.accel_clipped == 0);

  truth.specific_force_B = Eigen::Vector3d(0.0, 0.0, 9.8);
  Imu level(NoBias(), Rng::Stream(3, "imu"));
  CHECK(level.Sample(truth).accel_clipped == 0);
}

TEST_CASE("IMU determinism: the same seed gives identical samples and another seed different ones",
          "[imu][determinism]") {
  const ImuParams params;
  Imu a(params, Rng::Stream(42, "imu"));
  Imu b(params, Rng::Stream(42, "imu"));
  Imu c(params, Rng::Stream(43, "imu"));
  Truth truth = RestingLevel();
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    truth.t = SampleTimeNs(k, params.rate_hz);
    const auto sa = a.Sample(truth);
    const auto sb = b.Sample(truth);
    const auto sc = c.Sample(truth);
    REQUIRE(sa.specific_force_B == sb.specific_force_B);
    REQUIRE(sa.w_WB_B == sb.w_WB_B);
    if (sa.specific_force_B != sc.specific_force_B && sa.w_WB_B != sc.w_WB_B) ++differing;
  }
  CHECK(a.accel_bias() == b.accel_bias());
  CHECK(differing == 1000);
}

TEST_CASE("IMU rejects out-of-range parameters", "[imu]") {
  ImuParams p;
  p.rate_hz = 0.0;
  CHECK_THROWS_AS(Imu(p, Rng(1)), boomerang::ParamError);
  p = ImuParams{};
  p.gyro_noise_density = -1.0;
  CHECK_THROWS_AS(Imu(p, Rng(1)), boomerang::ParamError);
  p = ImuParams{};
  p.accel_range = std::nan("");
  CHECK_THROWS_AS(Imu(p, Rng(1)), boomerang::ParamError);
}

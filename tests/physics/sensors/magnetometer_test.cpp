#include "physics/sensors/magnetometer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "tests/physics/sensors/stats.h"

using boomerang::Rng;
using boomerang::physics::Magnetometer;
using boomerang::physics::MagnetometerParams;
using boomerang::physics::Truth;
using boomerang::test::RunningStats;
using boomerang::test::SampleTimeNs;

namespace {
constexpr double kDegToRad = 0.017453292519943295;

Truth AtYaw(double yaw_deg) {
  Truth truth;
  truth.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()));
  return truth;
}
}  // namespace

TEST_CASE("Earth field in ENU from intensity and declination and inclination", "[magnetometer]") {
  const MagnetometerParams p;  // Eugene, WMM-2025
  const Eigen::Vector3d b = Magnetometer::FieldInWorld(p);
  CHECK(b.norm() == Approx(50.82e-6));
  // The WMM's own components there (nT): north 20 067, east 5 142, down 46 406.
  CHECK(b.x() == Approx(5142.3e-9).epsilon(0.005));
  CHECK(b.y() == Approx(20067.3e-9).epsilon(0.005));
  CHECK(b.z() == Approx(-46406.1e-9).epsilon(0.005));
  // Declination: east of north; inclination: below the horizon.
  CHECK(std::atan2(b.x(), b.y()) / kDegToRad == Approx(p.declination_deg));
  CHECK(std::atan2(-b.z(), std::hypot(b.x(), b.y())) / kDegToRad == Approx(p.inclination_deg));
}

TEST_CASE("Magnetometer reads the field rotated into the body at yaw 0 and yaw 90", "[magnetometer]") {
  MagnetometerParams p;
  p.noise_sigma_T = 0.0;
  Magnetometer mag(p, Rng::Stream(1, "magnetometer"));
  const double f = p.field_intensity_T;
  const double ci = std::cos(p.inclination_deg * kDegToRad), si = std::sin(p.inclination_deg * kDegToRad);
  const double cd = std::cos(p.declination_deg * kDegToRad), sd = std::sin(p.declination_deg * kDegToRad);

  // Yaw 0: body x (forward) points east, y north.
  const auto s0 = mag.Sample(AtYaw(0.0));
  CHECK(s0.field_B.x() == Approx(f * ci * sd));
  CHECK(s0.field_B.y() == Approx(f * ci * cd));
  CHECK(s0.field_B.z() == Approx(-f * si));

  // Yaw 90: forward points north, left points west.
  const auto s90 = mag.Sample(AtYaw(90.0));
  CHECK(s90.field_B.x() == Approx(f * ci * cd));
  CHECK(s90.field_B.y() == Approx(-f * ci * sd));
  CHECK(s90.field_B.z() == Approx(-f * si));

  // A compass heading from the body field recovers the yaw (less the declination).
  for (double yaw : {0.0, 37.0, 90.0, -120.0}) {
    const auto s = mag.Sample(AtYaw(yaw));
    // Magnetic north in the body frame is at angle atan2(y, x) from forward (CCW): yaw + that = 90 - D.
    const double north_from_forward = std::atan2(s.field_B.y(), s.field_B.x()) / kDegToRad;
    double residual = yaw + north_from_forward - (90.0 - p.declination_deg);
    residual = std::remainder(residual, 360.0);
    CHECK(std::abs(residual) < 1e-9);
  }
}

TEST_CASE("Magnetometer hard iron and white noise have the configured figures", "[magnetometer]") {
  MagnetometerParams p;
  p.hard_iron_bias_T = Eigen::Vector3d(1e-6, -2e-6, 0.5e-6);
  Magnetometer mag(p, Rng::Stream(2, "magnetometer"));
  const Truth truth = AtYaw(30.0);
  const Eigen::Vector3d ideal = truth.q_WB.toRotationMatrix().transpose() * mag.field_W();
  RunningStats err[3];
  for (int k = 0; k < 100000; ++k) {
    Truth t = truth;
    t.t = SampleTimeNs(k, p.rate_hz);
    const auto s = mag.Sample(t);
    for (int i = 0; i < 3; ++i) err[i].Add(s.field_B[i] - ideal[i]);
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(err[i].mean() - p.hard_iron_bias_T[i]) < 0.02 * p.noise_sigma_T);
    CHECK(err[i].stddev() == Approx(p.noise_sigma_T).epsilon(0.05));
  }
}

TEST_CASE("Magnetometer determinism: same seed identical and other seed different", "[magnetometer][determinism]") {
  const MagnetometerParams p;
  Magnetometer a(p, Rng::Stream(5, "magnetometer"));
  Magnetometer b(p, Rng::Stream(5, "magnetometer"));
  Magnetometer c(p, Rng::Stream(6, "magnetometer"));
  const Truth truth = AtYaw(10.0);
  for (int k = 0; k < 1000; ++k) {
    const auto sa = a.Sample(truth);
    REQUIRE(sa.field_B == b.Sample(truth).field_B);
    REQUIRE(sa.field_B != c.Sample(truth).field_B);
  }
}

TEST_CASE("Magnetometer rejects out-of-range parameters", "[magnetometer]") {
  MagnetometerParams p;
  p.inclination_deg = 91.0;
  CHECK_THROWS_AS(Magnetometer(p, Rng(1)), boomerang::ParamError);
  p = MagnetometerParams{};
  p.noise_sigma_T = -1e-9;
  CHECK_THROWS_AS(Magnetometer(p, Rng(1)), boomerang::ParamError);
}

#include "physics/world.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using namespace boomerang::physics;
using boomerang::Rng;
using Powers = std::array<double, 4>;

namespace {
constexpr double kG = 9.80665;

AirframeParams NoDragNoLag() {
  AirframeParams a;
  a.linear_drag_n_per_mps.setZero();
  a.drag_area_m2.setZero();
  a.motor.time_constant_s = 0.0;
  return a;
}

Powers All(double p) { return {p, p, p, p}; }
}  // namespace

TEST_CASE("World: free fall follows Bullet's symplectic Euler, v = -g t exactly", "[physics][world]") {
  const AirframeParams airframe = NoDragNoLag();
  const double dt = 0.001;
  World world(airframe, EnvironmentParams{}, dt, Rng::Stream(1, "turbulence"), {0, 0, 100.0});
  const double z0 = world.truth().p_WB.z();
  const int n = 2000;
  for (int k = 1; k <= n; ++k) {
    const Truth& t = world.Step(All(0.0));
    REQUIRE(t.v_WB.z() == Approx(-kG * k * dt).epsilon(1e-12));
    REQUIRE(t.a_WB.z() == Approx(-kG).epsilon(1e-9));
    REQUIRE(t.specific_force_B.norm() < 1e-8);  // an accelerometer in free fall reads zero
    REQUIRE_FALSE(t.on_ground);
  }
  const double t = n * dt;
  const double drop = z0 - world.truth().p_WB.z();
  // Semi-implicit Euler: x_n = g dt^2 n(n+1)/2, i.e. g t^2/2 plus g t dt/2.
  CHECK(drop == Approx(kG * dt * dt * n * (n + 1) / 2.0).epsilon(1e-9));
  CHECK(std::abs(drop - 0.5 * kG * t * t) / (0.5 * kG * t * t) == Approx(dt / t).epsilon(1e-6));
  CHECK(world.truth().p_WB.x() == 0.0);
  CHECK(world.truth().p_WB.y() == 0.0);
}

TEST_CASE("World: time is the tick count times dt in nanoseconds", "[physics][world]") {
  World world(AirframeParams{}, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"));
  CHECK(world.truth().t == 0);
  for (int k = 1; k <= 2500; ++k) REQUIRE(world.Step(All(0.0)).t == k * 1'000'000LL);
  CHECK(world.dt_ns() == 1'000'000);
  CHECK_THROWS(World(AirframeParams{}, EnvironmentParams{}, 1.0 / 3000.0, Rng::Stream(1, "t")));
}

TEST_CASE("World: resting on the ground is stable and the accelerometer reads +g up", "[physics][world]") {
  const AirframeParams airframe;
  World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {3.0, -2.0, 0.0}, 0.7);
  const double rest_z = 0.5 * airframe.collision_box_m.z();
  CHECK(world.truth().on_ground);
  for (int k = 0; k < 5000; ++k) {
    const Truth& t = world.Step(All(0.0));
    REQUIRE(t.on_ground);
    REQUIRE_FALSE(t.crashed);
    if (k >= 200) {
      REQUIRE(t.specific_force_B.z() == Approx(kG).epsilon(1e-3));
      // Bullet's contact solver leaves a jitter of a few 1e-4 m/s^2, far below IMU noise.
      REQUIRE(std::abs(t.specific_force_B.x()) < 2e-3);
      REQUIRE(std::abs(t.specific_force_B.y()) < 2e-3);
    }
  }
  const Truth& t = world.truth();
  CHECK(std::abs(t.p_WB.z() - rest_z) < 0.005);  // within Bullet's contact slop
  CHECK(std::abs(t.p_WB.x() - 3.0) < 1e-6);
  CHECK(std::abs(t.p_WB.y() + 2.0) < 1e-6);
  CHECK(t.v_WB.norm() < 1e-4);
  CHECK(t.w_WB_B.norm() < 1e-4);
  // Still facing where it started.
  const Eigen::Vector3d x_B = t.q_WB * Eigen::Vector3d::UnitX();
  CHECK(std::atan2(x_B.y(), x_B.x()) == Approx(0.7).epsilon(1e-6));
}

TEST_CASE("World: hover power holds altitude", "[physics][world]") {
  const AirframeParams airframe = NoDragNoLag();
  const double p = HoverPower(airframe, kG);
  World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
  const double z0 = world.truth().p_WB.z();
  for (int k = 0; k < 3000; ++k) {
    const Truth& t = world.Step(All(p));
    REQUIRE(std::abs(t.a_WB.z()) < 1e-9);
    REQUIRE(t.specific_force_B.z() == Approx(kG).epsilon(1e-12));
  }
  CHECK(std::abs(world.truth().p_WB.z() - z0) < 1e-9);
  CHECK(world.truth().w_WB_B.norm() < 1e-12);
  CHECK(world.truth().motor_rpm[0] == Approx(airframe.motor.max_rpm * p));

  // With the motor lag, it holds once the motors have spun up (after ~20 time constants).
  AirframeParams with_lag = NoDragNoLag();
  with_lag.motor.time_constant_s = 0.025;
  World lagged(with_lag, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
  for (int k = 0; k < 1000; ++k) lagged.Step(All(HoverPower(with_lag, kG)));
  CHECK(std::abs(lagged.truth().a_WB.z()) < 1e-6);
}

TEST_CASE("World: differential thrust at the arms rolls and pitches the right way", "[physics][world]") {
  const AirframeParams airframe = NoDragNoLag();
  const double p = HoverPower(airframe, kG);
  const double d = 0.02;
  SECTION("left motors (1, 2) stronger: roll right-hand about +x, left side up") {
    World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
    for (int k = 0; k < 100; ++k) world.Step({p - d, p + d, p + d, p - d});
    const Eigen::Vector3d w = world.truth().w_WB_B;
    CHECK(w.x() > 0.1);
    // One CCW and one CW motor sped up: no yaw; symmetric front/rear: no pitch.
    CHECK(std::abs(w.y()) < 1e-9 * w.x());
    CHECK(std::abs(w.z()) < 1e-3 * w.x());
    // A pure torque: the rate matches tau / Ixx with tau = 2 * arm_y * dT.
    const double rpm_hi = airframe.motor.max_rpm * (p + d), rpm_lo = airframe.motor.max_rpm * (p - d);
    const double dT = airframe.motor.thrust_coefficient_n_per_rpm2 * (rpm_hi * rpm_hi - rpm_lo * rpm_lo);
    const double tau = 2.0 * airframe.arm_length_m / std::sqrt(2.0) * dT;
    CHECK(w.x() == Approx(tau / airframe.inertia_kgm2.x() * 0.1).epsilon(0.01));
    // Left side up.
    const Eigen::Vector3d y_B = world.truth().q_WB * Eigen::Vector3d::UnitY();
    CHECK(y_B.z() > 0.0);
  }
  SECTION("front motors (0, 2) stronger: nose up, negative pitch rate about +y") {
    World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
    for (int k = 0; k < 100; ++k) world.Step({p + d, p - d, p + d, p - d});
    const Eigen::Vector3d w = world.truth().w_WB_B;
    CHECK(w.y() < -0.1);
    CHECK(std::abs(w.x()) < 1e-9 * std::abs(w.y()));
    const Eigen::Vector3d x_B = world.truth().q_WB * Eigen::Vector3d::UnitX();
    CHECK(x_B.z() > 0.0);
  }
}

TEST_CASE("World: each motor's thrust acts at its own arm, exactly (one step from rest)", "[physics][world]") {
  // From rest there is no gyroscopic term, so one Bullet step gives w_B = dt I^-1 tau_B and
  // v = dt (F / m + g) with tau_B = sum p_BM x (0, 0, f) - spin Q z_B: any error in the arm
  // moments, their signs or the reaction torques shows, whatever the heading.
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    AirframeParams airframe = NoDragNoLag();
    airframe.motor.torque_model = model;
    const double dt = 0.001;
    World world(airframe, EnvironmentParams{}, dt, Rng::Stream(1, "t"), {3.0, -2.0, 10.0}, 0.7);
    const Powers power{0.55, 0.8, 0.62, 0.71};
    const Eigen::Quaterniond q0 = world.truth().q_WB;
    const Truth& t = world.Step(power);
    Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
    double thrust = 0.0;
    for (int i = 0; i < 4; ++i) {
      Motor motor(airframe.motor);
      motor.Step(power[i], dt);
      const MotorMount& m = world.motor_mounts()[i];
      thrust += motor.Thrust();
      tau_B += m.p_BM.cross(Eigen::Vector3d(0.0, 0.0, motor.Thrust()));
      tau_B.z() -= m.spin_direction * motor.ReactionTorque();
    }
    const Eigen::Vector3d w_expected = dt * tau_B.cwiseQuotient(airframe.inertia_kgm2);
    INFO("torque model " << TorqueModelName(model));
    for (int a = 0; a < 3; ++a) CHECK(t.w_WB_B[a] == Approx(w_expected[a]).epsilon(1e-9).margin(1e-15));
    const Eigen::Vector3d v_expected =
        dt * (q0 * Eigen::Vector3d(0.0, 0.0, thrust / airframe.mass_kg) - Eigen::Vector3d(0.0, 0.0, kG));
    for (int a = 0; a < 3; ++a) CHECK(t.v_WB[a] == Approx(v_expected[a]).epsilon(1e-9).margin(1e-15));
  }
}

TEST_CASE("World: CCW motors speeding up yaw the body clockwise (negative z)", "[physics][world]") {
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    AirframeParams airframe = NoDragNoLag();
    airframe.motor.torque_model = model;
    const double p = HoverPower(airframe, kG);
    const double d = 0.02;
    World ccw(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
    World cw(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 10.0});
    for (int k = 0; k < 100; ++k) {
      ccw.Step({p + d, p + d, p - d, p - d});  // 0 and 1 spin CCW
      cw.Step({p - d, p - d, p + d, p + d});   // 2 and 3 spin CW
    }
    INFO("torque model " << TorqueModelName(model));
    CHECK(ccw.truth().w_WB_B.z() < -1e-3);
    CHECK(cw.truth().w_WB_B.z() > 1e-3);
    CHECK(cw.truth().w_WB_B.z() == Approx(-ccw.truth().w_WB_B.z()).epsilon(1e-9));
    // Diagonal pairs: no roll or pitch.
    CHECK(std::abs(ccw.truth().w_WB_B.x()) < 1e-9);
    CHECK(std::abs(ccw.truth().w_WB_B.y()) < 1e-9);
  }
}

TEST_CASE("World: a hard drop crashes, a gentle one does not", "[physics][world]") {
  const AirframeParams airframe;
  SECTION("5 m drop") {
    World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 5.0});
    bool touched = false;
    for (int k = 0; k < 3000; ++k) {
      const Truth& t = world.Step(All(0.0));
      if (t.on_ground && !touched) {
        touched = true;
        CHECK(t.crashed);  // on the tick it touches
      }
    }
    CHECK(touched);
    CHECK(world.truth().crashed);
    CHECK(world.crash_cause() == CrashCause::kHardTouchdown);
    CHECK(world.CrashReason().find("hard touchdown at ") == 0);
    // Drag takes some speed off the 9.9 m/s of a vacuum drop.
    CHECK(std::stod(world.CrashReason().substr(18)) > 8.0);
  }
  SECTION("0.3 m drop (2.4 m/s)") {
    World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"), {0, 0, 0.3});
    for (int k = 0; k < 2000; ++k) world.Step(All(0.0));
    CHECK(world.truth().on_ground);
    CHECK_FALSE(world.truth().crashed);
    CHECK(world.CrashReason().empty());
  }
  SECTION("tipping over on the ground") {
    World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"));
    bool crashed = false;
    for (int k = 0; k < 3000 && !crashed; ++k) crashed = world.Step({0.0, 0.8, 0.8, 0.0}).crashed;
    CHECK(crashed);
    CHECK(world.crash_cause() == CrashCause::kTippedOver);
    CHECK(world.CrashReason().find("tipped over") == 0);
    for (int k = 0; k < 100; ++k) world.Step(All(0.0));
    CHECK(world.truth().crashed);  // latched
  }
}

TEST_CASE("World: take off, fly clear of the ground and land again", "[physics][world]") {
  const AirframeParams airframe = NoDragNoLag();
  const double hover = HoverPower(airframe, kG);
  World world(airframe, EnvironmentParams{}, 0.001, Rng::Stream(1, "t"));
  const double expected_a = (0.81 - 1.0) * kG;  // thrust at 0.9 of hover power is 0.81 of the weight
  double max_z = 0.0;
  int checked = 0;
  for (int k = 0; k < 6000; ++k) {
    const double p = k < 1000 ? 1.1 * hover : 0.9 * hover;
    const Truth& t = world.Step({p, p, p, p});
    max_z = std::max(max_z, t.p_WB.z());
    if (k > 1000 && t.p_WB.z() > 0.6) {
      // Clear of the ground no contact force is left over from the take-off.
      REQUIRE_FALSE(t.on_ground);
      REQUIRE(t.a_WB.z() == Approx(expected_a).epsilon(1e-9));
      ++checked;
    }
  }
  CHECK(checked > 1000);
  CHECK(max_z > 2.0);
  CHECK(world.truth().on_ground);
  CHECK_FALSE(world.truth().crashed);  // about 2.9 m/s at touchdown
  CHECK(std::abs(world.truth().v_WB.z()) < 1e-3);
}

TEST_CASE("World: steady wind drags the drone downwind", "[physics][world]") {
  AirframeParams airframe;
  airframe.motor.time_constant_s = 0.0;
  EnvironmentParams env;
  env.wind.speed_mps = 6.0;
  env.wind.direction_from_deg = 0.0;  // from the north
  World world(airframe, env, 0.001, Rng::Stream(1, "t"), {0, 0, 20.0});
  for (int k = 0; k < 2000; ++k) world.Step(All(HoverPower(airframe, kG)));
  const Truth& t = world.truth();
  CHECK(t.wind_W.isApprox(Eigen::Vector3d(0, -6, 0)));
  CHECK(t.v_WB.y() < -1.0);  // blown south
  CHECK(std::abs(t.v_WB.x()) < 1e-6);
  CHECK(t.v_WB.y() > -6.0);  // never faster than the air
}

TEST_CASE("World: a log wind profile blows harder high than low", "[physics][world]") {
  AirframeParams airframe;
  airframe.motor.time_constant_s = 0.0;
  EnvironmentParams env;
  env.wind.speed_mps = 8.0;
  env.wind.direction_from_deg = 0.0;  // from the north
  env.wind.profile = WindProfile::kLog;
  env.wind.reference_height_m = 10.0;
  World high(airframe, env, 0.001, Rng::Stream(1, "t"), {0, 0, 100.0});
  World low(airframe, env, 0.001, Rng::Stream(1, "t"), {0, 0, 3.0});
  const double hover = HoverPower(airframe, kG);
  for (int k = 0; k < 1000; ++k) {
    high.Step(All(hover));
    low.Step(All(hover));
  }
  // The air moves south at the profile's speed where each body is.
  CHECK(-high.truth().wind_W.y() == Approx(8.0 * WindProfileFactor(env.wind, high.truth().p_WB.z())));
  CHECK(-low.truth().wind_W.y() == Approx(8.0 * WindProfileFactor(env.wind, low.truth().p_WB.z())));
  CHECK(-high.truth().wind_W.y() > 10.0);
  CHECK(-low.truth().wind_W.y() < 7.0);
  CHECK(high.truth().v_WB.y() < low.truth().v_WB.y());  // blown south faster up high
}

namespace {
bool SameTruth(const Truth& a, const Truth& b) {
  return a.t == b.t && a.p_WB == b.p_WB && a.q_WB.coeffs() == b.q_WB.coeffs() && a.v_WB == b.v_WB &&
         a.w_WB_B == b.w_WB_B && a.a_WB == b.a_WB && a.specific_force_B == b.specific_force_B && a.wind_W == b.wind_W &&
         a.motor_rpm == b.motor_rpm && a.on_ground == b.on_ground && a.crashed == b.crashed;
}
}  // namespace

TEST_CASE("World: two worlds with the same inputs give bit-identical truth", "[physics][world]") {
  AirframeParams airframe;
  EnvironmentParams env;
  env.wind.speed_mps = 5.0;
  env.wind.direction_from_deg = 250.0;
  env.turbulence.enabled = true;
  env.turbulence.w20_mps = 7.7;
  World a(airframe, env, 0.001, Rng::Stream(42, "turbulence"), {1, 2, 0}, 0.3);
  World b(airframe, env, 0.001, Rng::Stream(42, "turbulence"), {1, 2, 0}, 0.3);
  World other(airframe, env, 0.001, Rng::Stream(43, "turbulence"), {1, 2, 0}, 0.3);
  const double hover = HoverPower(airframe, kG);
  bool differs = false;
  for (int k = 0; k < 4000; ++k) {
    // Take off, wobble, land: contacts, lag and turbulence all exercised.
    const double base = k < 2500 ? hover * 1.05 : hover * 0.9;
    const double s = 0.03 * std::sin(0.01 * k);
    const Powers p = {base + s, base - s, base + 0.5 * s, base - 0.5 * s};
    const Truth& ta = a.Step(p);
    const Truth& tb = b.Step(p);
    REQUIRE(SameTruth(ta, tb));
    differs = differs || !SameTruth(ta, other.Step(p));
  }
  CHECK(differs);  // the turbulence stream matters
  CHECK(a.truth().p_WB.z() != 0.0);
}

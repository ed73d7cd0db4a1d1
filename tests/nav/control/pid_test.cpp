#include "nav/control/pid.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

using boomerang::nav::DerivativeMode;
using boomerang::nav::DerivativeSource;
using boomerang::nav::IntegralMode;
using boomerang::nav::Pid;
using boomerang::nav::PidParams;
using Catch::Matchers::WithinAbs;

namespace {
PidParams Gains(double kp, double ki, double kd) {
  PidParams p;
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  return p;
}
}  // namespace

TEST_CASE("P term is kp times the error", "[pid]") {
  Pid pid(Gains(2.5, 0.0, 0.0));
  REQUIRE(pid.Update(0.4, 0.01) == 2.5 * 0.4);
  REQUIRE(pid.Update(1.0, 0.3, 0.01) == 2.5 * 0.7);
  REQUIRE(pid.p_term() == 2.5 * 0.7);
}

TEST_CASE("I term per step sums errors, per second sums error * dt", "[pid]") {
  PidParams p = Gains(0.0, 0.5, 0.0);
  p.integral_mode = IntegralMode::kPerStep;
  Pid step(p);
  p.integral_mode = IntegralMode::kPerSecond;
  Pid second(p);
  const double dt = 0.1;
  for (double e : {2.0, 2.0, -1.0}) {
    step.Update(e, dt);
    second.Update(e, dt);
  }
  REQUIRE_THAT(step.output(), WithinAbs(0.5 * 3.0, 1e-15));
  REQUIRE_THAT(second.output(), WithinAbs(0.5 * 3.0 * dt, 1e-15));
}

TEST_CASE("D term per step is a plain difference, per second divides by dt", "[pid]") {
  PidParams p = Gains(0.0, 0.0, 10.0);
  p.derivative_mode = DerivativeMode::kPerStep;
  Pid step(p);
  p.derivative_mode = DerivativeMode::kPerSecond;
  Pid second(p);
  const double dt = 0.02;
  // The very first sample has no predecessor: no derivative kick.
  REQUIRE(step.Update(1.0, dt) == 0.0);
  REQUIRE(second.Update(1.0, dt) == 0.0);
  REQUIRE_THAT(step.Update(3.0, dt), WithinAbs(10.0 * 2.0, 1e-12));
  REQUIRE_THAT(second.Update(3.0, dt), WithinAbs(10.0 * 2.0 / dt, 1e-9));
}

TEST_CASE("Derivative on measurement ignores setpoint steps", "[pid]") {
  PidParams p = Gains(0.0, 0.0, 1.0);
  p.derivative_source = DerivativeSource::kMeasurement;
  Pid pid(p);
  pid.Update(0.0, 0.0, 0.1);
  REQUIRE(pid.Update(5.0, 0.0, 0.1) == 0.0);  // setpoint jumped: no kick
  // The measurement rising by 0.2 is the error falling by 0.2: same sign as on-error.
  REQUIRE_THAT(pid.Update(5.0, 0.2, 0.1), WithinAbs(-0.2 / 0.1, 1e-12));
  PidParams q = Gains(0.0, 0.0, 1.0);
  Pid on_error(q);
  on_error.Update(0.0, 0.0, 0.1);
  REQUIRE_THAT(on_error.Update(5.0, 0.0, 0.1), WithinAbs(5.0 / 0.1, 1e-9));
}

TEST_CASE("Output clamp and integral anti-windup", "[pid]") {
  PidParams p = Gains(1.0, 1.0, 0.0);
  p.integral_mode = IntegralMode::kPerStep;
  p.output_min = -2.0;
  p.output_max = 2.0;
  p.integral_limit = 1.5;
  Pid pid(p);
  for (int i = 0; i < 100; ++i) pid.Update(1.0, 0.01);
  REQUIRE(pid.output() == 2.0);  // clamped
  REQUIRE(pid.i_term() == 1.5);  // held at the limit, not 100
  // No wind-up: one step of opposite error moves the I term straight away.
  pid.Update(-1.0, 0.01);
  REQUIRE_THAT(pid.i_term(), WithinAbs(0.5, 1e-12));
  REQUIRE_THAT(pid.output(), WithinAbs(-1.0 + 0.5, 1e-12));
}

TEST_CASE("Reset clears the integral and the derivative memory", "[pid]") {
  PidParams p = Gains(0.0, 1.0, 1.0);
  p.derivative_mode = DerivativeMode::kPerStep;
  p.integral_mode = IntegralMode::kPerStep;
  Pid pid(p);
  pid.Update(1.0, 0.02);
  pid.Update(4.0, 0.02);
  REQUIRE(pid.i_term() == 5.0);
  pid.Reset();
  REQUIRE(pid.output() == 0.0);
  // First step after the reset: only the fresh integral, no derivative of (9 - 4).
  REQUIRE(pid.Update(9.0, 0.02) == 9.0);
  REQUIRE(pid.d_term() == 0.0);
}

TEST_CASE("Derivative low-pass is first order", "[pid]") {
  PidParams p = Gains(0.0, 0.0, 1.0);
  p.derivative_lpf_hz = 10.0;
  Pid pid(p);
  const double dt = 0.01;
  const double tau = 1.0 / (2.0 * std::numbers::pi * 10.0);
  const double alpha = dt / (dt + tau);
  pid.Update(0.0, dt);
  REQUIRE_THAT(pid.Update(1.0, dt), WithinAbs(alpha * 100.0, 1e-9));  // ramp of slope 100/s
  for (int k = 2; k < 200; ++k) pid.Update(static_cast<double>(k), dt);
  REQUIRE_THAT(pid.d_term(), WithinAbs(100.0, 1e-6));
}

TEST_CASE("Incremental form accumulates its output and clamps the accumulator", "[pid]") {
  PidParams p = Gains(1.0, 0.0, 0.0);
  p.incremental = true;
  p.output_max = 5.0;
  Pid pid(p);
  REQUIRE(pid.Update(2.0, 0.02) == 2.0);
  REQUIRE(pid.Update(2.0, 0.02) == 4.0);
  REQUIRE(pid.Update(2.0, 0.02) == 5.0);
  REQUIRE(pid.Update(-1.0, 0.02) == 4.0);  // the clamp did not wind up
  pid.Reset();
  REQUIRE(pid.Update(1.0, 0.02) == 1.0);
}

TEST_CASE("Invalid PID parameters are rejected", "[pid]") {
  PidParams p;
  p.output_min = 1.0;
  p.output_max = -1.0;
  REQUIRE_THROWS_AS(Pid(p), boomerang::ParamError);
  PidParams q;
  q.integral_limit = -1.0;
  REQUIRE_THROWS_AS(Pid(q), boomerang::ParamError);
  PidParams r;
  r.kp = std::nan("");
  REQUIRE_THROWS_AS(Pid(r), boomerang::ParamError);
}

TEST_CASE("HoldIntegral freezes the integral until released or reset", "[pid]") {
  PidParams p = Gains(0.0, 1.0, 0.0);
  p.integral_mode = IntegralMode::kPerStep;
  Pid pid(p);
  pid.Update(2.0, 0.01);
  pid.HoldIntegral(true);
  pid.Update(5.0, 0.01);
  REQUIRE(pid.i_term() == 2.0);
  pid.HoldIntegral(false);
  pid.Update(1.0, 0.01);
  REQUIRE(pid.i_term() == 3.0);
  pid.HoldIntegral(true);
  pid.Reset();
  pid.Update(1.0, 0.01);
  REQUIRE(pid.i_term() == 1.0);
}

TEST_CASE("The derivative filter follows a change of dt", "[pid]") {
  // Its coefficient is cached per dt: a caller that changes dt gets the new one.
  PidParams p = Gains(0.0, 0.0, 1.0);
  p.derivative_lpf_hz = 5.0;
  p.derivative_mode = DerivativeMode::kPerStep;
  Pid pid(p);
  const double tau = 1.0 / (2.0 * std::numbers::pi * 5.0);
  double filtered = 0.0;
  double x = 0.0;
  pid.Update(x, 0.01);
  for (double dt : {0.01, 0.01, 0.002, 0.002, 0.05, 0.01}) {
    x += 1.0;
    filtered += dt / (dt + tau) * (1.0 - filtered);
    REQUIRE(pid.Update(x, dt) == filtered);
  }
}

TEST_CASE("The integral limit bounds the accumulator whatever the sign of ki", "[pid]") {
  for (double ki : {2.0, -2.0}) {
    PidParams p = Gains(0.0, ki, 0.0);
    p.integral_limit = 3.0;
    p.integral_mode = IntegralMode::kPerStep;
    Pid pid(p);
    for (int k = 0; k < 10; ++k) pid.Update(1.0, 0.01);
    REQUIRE(pid.i_term() == ki * 1.5);  // accumulator held at 3 / |ki|
  }
}

TEST_CASE("The integral's cap can change in flight", "[pid]") {
  PidParams p = Gains(0.0, 1.0, 0.0);
  p.integral_mode = IntegralMode::kPerStep;
  p.integral_limit = 1.5;
  Pid pid(p);
  for (int i = 0; i < 10; ++i) pid.Update(1.0, 0.01);
  REQUIRE(pid.i_term() == 1.5);
  pid.SetIntegralLimit(std::numeric_limits<double>::infinity());  // no cap: it goes on integrating
  for (int i = 0; i < 10; ++i) pid.Update(1.0, 0.01);
  CHECK(pid.i_term() == 11.5);
  pid.SetIntegralLimit(4.0);  // a cap again: the accumulator is held to it at once
  pid.Update(0.0, 0.01);
  CHECK(pid.i_term() == 4.0);
}

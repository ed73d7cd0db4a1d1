#include "nav/control/stabiliser.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "nav/control/attitude.h"
#include "nav/control/gain_profile.h"
#include "tests/nav/control/quad_model.h"

using namespace boomerang;
using namespace boomerang::nav;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

msgs::NavEstimate Level(double yaw = 0.0) {
  msgs::NavEstimate e;
  e.q_WB = FromEulerZyx({0.0, 0.0, yaw});
  e.position_valid = true;
  return e;
}

struct StepResult {
  double overshoot = 0.0;        // fraction of the step beyond it
  double settle_s = 0.0;         // last time outside the band, after the step
  double max_after = 0.0;        // largest |error| / step from check_after_s on
  double height_change_m = 0.0;  // at the end
};

// Hover 1 s, then step one command; the stabiliser runs at its rate on a 1 kHz model.
enum class Axis { kRoll, kYaw, kHeight };
StepResult RunStep(const StabiliserParams& params, Axis axis, double step, double seconds, double check_after_s = 1.0) {
  constexpr double kBand = 0.05;
  Stabiliser stab(params);
  test::QuadModel model;
  const int period = static_cast<int>(std::lround(1000.0 / params.rate_hz));
  msgs::AttitudeHeightCommand cmd;
  msgs::MotorCommand motors;
  motors.power.fill(params.hover_power);
  StepResult r;
  double peak = 0.0;
  const int steps = static_cast<int>((1.0 + seconds) * 1000.0);
  for (int k = 0; k < steps; ++k) {
    const double t = k * 1e-3;
    if (k == 1000) {
      if (axis == Axis::kRoll) cmd.roll = step;
      if (axis == Axis::kYaw) cmd.yaw = step;
      if (axis == Axis::kHeight) cmd.height_m = step;
    }
    if (k % period == 0) motors = stab.Update(model.Estimate(), cmd, k * 1'000'000LL);
    model.Step(motors, 1e-3);
    if (k < 1000) continue;
    const EulerZyx e = ToEulerZyx(model.q_);
    const double y = axis == Axis::kRoll ? e.roll : axis == Axis::kYaw ? e.yaw : model.p_W_.z();
    peak = std::max(peak, y / step);
    const double err = std::abs(y - step) / std::abs(step);
    if (err > kBand) r.settle_s = t - 1.0;
    if (t >= 1.0 + check_after_s) r.max_after = std::max(r.max_after, err);
  }
  r.overshoot = peak - 1.0;
  r.height_change_m = model.p_W_.z();
  return r;
}

}  // namespace

TEST_CASE("Stabiliser holds a level hover at the hover power", "[stabiliser]") {
  for (const GainProfile& g : {PaperGains(), TunedGains()}) {
    Stabiliser stab(g.stabiliser);
    const msgs::MotorCommand out = stab.Update(Level(), {}, 123);
    REQUIRE(out.t_sample == 123);
    for (double p : out.power) REQUIRE_THAT(p, WithinAbs(g.stabiliser.hover_power, 1e-12));
  }
}

TEST_CASE("Stabiliser signs: roll, pitch and yaw commands raise the right motors", "[stabiliser]") {
  for (const GainProfile& g : {PaperGains(), TunedGains()}) {
    INFO(g.name);
    Stabiliser stab(g.stabiliser);
    msgs::AttitudeHeightCommand cmd;
    cmd.roll = 5.0 * kDeg;  // right side down: lift the left motors 1 and 2
    msgs::MotorCommand m = stab.Update(Level(), cmd, 0);
    REQUIRE(m.power[1] > m.power[0]);
    REQUIRE(m.power[2] > m.power[3]);
    stab.Reset();
    cmd = {};
    cmd.pitch = 5.0 * kDeg;  // nose down: lift the rear motors 1 and 3
    m = stab.Update(Level(), cmd, 0);
    REQUIRE(m.power[1] > m.power[0]);
    REQUIRE(m.power[3] > m.power[2]);
    stab.Reset();
    cmd = {};
    cmd.yaw = 5.0 * kDeg;  // turn left (CCW): speed up the CW motors 2 and 3
    m = stab.Update(Level(), cmd, 0);
    REQUIRE(m.power[2] > m.power[0]);
    REQUIRE(m.power[3] > m.power[1]);
    stab.Reset();
    cmd = {};
    cmd.height_m = 1.0;  // climb: every motor up
    m = stab.Update(Level(), cmd, 0);
    for (double p : m.power) REQUIRE(p > g.stabiliser.hover_power);
  }
}

TEST_CASE("Yaw error wraps across +-pi", "[stabiliser]") {
  StabiliserParams p = TunedGains().stabiliser;
  p.yaw_angle.kd = 0.1;  // derivative on measurement: would kick if yaw jumped by 2 pi
  Stabiliser stab(p);
  msgs::AttitudeHeightCommand cmd;
  cmd.yaw = -179.0 * kDeg;  // from 179 deg, the short way is +2 deg (CCW)
  stab.Update(Level(179.0 * kDeg), cmd, 0);
  REQUIRE_THAT(stab.debug().rate_setpoint.z(), WithinAbs(TunedGains().stabiliser.yaw_angle.kp * 2.0 * kDeg, 1e-9));
  // Crossing the seam (+1.5 deg, CCW) brakes a little; a 2 pi jump would have given +clamp.
  stab.Update(Level(-179.5 * kDeg), cmd, 0);
  const double expect = p.yaw_angle.kp * 0.5 * kDeg - p.yaw_angle.kd * 1.5 * kDeg * p.rate_hz;
  REQUIRE_THAT(stab.debug().rate_setpoint.z(), WithinAbs(expect, 1e-9));
}

TEST_CASE("Tilt compensation raises the collective by 1/cos(tilt)", "[stabiliser]") {
  const StabiliserParams p = TunedGains().stabiliser;
  Stabiliser stab(p);
  msgs::NavEstimate est = Level();
  est.q_WB = FromEulerZyx({20.0 * kDeg, 0.0, 0.0});
  msgs::AttitudeHeightCommand cmd;
  cmd.roll = 20.0 * kDeg;
  stab.Update(est, cmd, 0);
  REQUIRE_THAT(stab.debug().thrust_n,
               WithinAbs(stab.mixer().UniformThrust(p.hover_power) / std::cos(20.0 * kDeg), 1e-9));
}

TEST_CASE("The command's thrust cap limits the collective of both mixers", "[stabiliser]") {
  for (const GainProfile& g : {TunedGains(), PaperGains()}) {
    INFO("profile " << g.name);
    const StabiliserParams& p = g.stabiliser;
    Stabiliser free_(p), capped(p);
    const double hover_thrust = capped.mixer().UniformThrust(p.hover_power);
    msgs::AttitudeHeightCommand cmd;
    cmd.height_m = 5.0;  // far above: the height loop asks for more than hover thrust
    msgs::MotorCommand uncapped_out, capped_out;
    for (int i = 0; i < 20; ++i) {
      uncapped_out = free_.Update(Level(), cmd, 0);
      msgs::AttitudeHeightCommand c = cmd;
      c.max_thrust_ratio = 0.3;
      capped_out = capped.Update(Level(), c, 0);
    }
    const BodyWrench want_free = MotorWrench(p.mixer, uncapped_out.power);
    const BodyWrench got = MotorWrench(p.mixer, capped_out.power);
    CHECK(want_free.thrust_n > hover_thrust);
    CHECK_THAT(got.thrust_n, WithinAbs(0.3 * hover_thrust, 1e-6 * hover_thrust));
  }
}

TEST_CASE("A stabilized command's collective is flown as given, whatever the height", "[stabiliser]") {
  for (const GainProfile& g : {TunedGains(), PaperGains()}) {
    INFO("profile " << g.name);
    const StabiliserParams& p = g.stabiliser;
    Stabiliser stab(p);
    const double hover_thrust = stab.mixer().UniformThrust(p.hover_power);
    msgs::AttitudeHeightCommand cmd;
    cmd.height_m = 50.0;  // ignored: far above, the height loops would ask for all they have
    for (double ratio : {0.5, 1.0, 1.4}) {
      cmd.collective_ratio = ratio;
      const BodyWrench w = MotorWrench(p.mixer, stab.Update(Level(), cmd, 0).power);
      CHECK_THAT(w.thrust_n, WithinAbs(ratio * hover_thrust, 1e-3 * hover_thrust));
    }
    // Back to the height loops (NaN), they start afresh: the first step is the one of a
    // stabiliser that never flew stabilized.
    Stabiliser fresh(p);
    cmd.collective_ratio = std::numeric_limits<double>::quiet_NaN();
    CHECK(stab.Update(Level(), cmd, 0).power == fresh.Update(Level(), cmd, 0).power);
  }
}

TEST_CASE("Below the hover thrust the cap scales the torques too and a zero cap stops every motor", "[stabiliser]") {
  for (const GainProfile& g : {TunedGains(), PaperGains()}) {
    INFO("profile " << g.name);
    const StabiliserParams& p = g.stabiliser;
    msgs::AttitudeHeightCommand cmd;
    cmd.roll = 10.0 * kDeg;  // the estimate is level: a large roll error, as on the ground
    auto wrench_at = [&](double cap) {
      Stabiliser stab(p);
      msgs::AttitudeHeightCommand c = cmd;
      c.max_thrust_ratio = cap;
      return MotorWrench(p.mixer, stab.Update(Level(), c, 0).power);
    };
    const BodyWrench full = wrench_at(1.0);
    const BodyWrench quarter = wrench_at(0.25);
    REQUIRE(std::abs(full.torque_B.x()) > 1e-6);  // N m; the paper gains give ~5e-4 in one step
    CHECK_THAT(quarter.torque_B.x(), WithinAbs(0.25 * full.torque_B.x(), 1e-6 * std::abs(full.torque_B.x())));
    // The mixer serves roll torque before the collective: without the torque scaling a
    // zero cap left two motors spinning.
    Stabiliser stab(p);
    msgs::AttitudeHeightCommand zero = cmd;
    zero.max_thrust_ratio = 0.0;
    for (double power : stab.Update(Level(), zero, 0).power) CHECK(power == 0.0);
  }
}

TEST_CASE("Once maybe landed the attitude loops hold their integrals", "[stabiliser]") {
  const StabiliserParams p = TunedGains().stabiliser;
  REQUIRE(p.roll_rate.ki > 0.0);
  msgs::AttitudeHeightCommand cmd;
  cmd.roll = 5.0 * kDeg;  // a lean the ground does not let the vehicle take
  auto roll_output_after = [&](bool maybe_landed, int steps) {
    Stabiliser stab(p);
    msgs::AttitudeHeightCommand c = cmd;
    c.maybe_landed = maybe_landed;
    for (int i = 0; i < steps; ++i) stab.Update(Level(), c, 0);
    return stab.debug().attitude_output.x();
  };
  // In the air the constant error integrates; on the ground the output stays put.
  CHECK(roll_output_after(false, 250) > roll_output_after(false, 2) + 1e-3);
  CHECK(roll_output_after(true, 250) == roll_output_after(true, 2));
}

TEST_CASE("Reset returns the stabiliser to its fresh state", "[stabiliser]") {
  const StabiliserParams p = TunedGains().stabiliser;
  Stabiliser used(p);
  Stabiliser fresh(p);
  msgs::AttitudeHeightCommand cmd;
  cmd.roll = 0.2;
  cmd.height_m = 3.0;
  msgs::NavEstimate est = Level();
  for (int i = 0; i < 50; ++i) {
    est.w_WB_B.x() = 0.01 * i;
    used.Update(est, cmd, 0);
  }
  used.Reset();
  const msgs::MotorCommand a = used.Update(Level(), cmd, 0);
  const msgs::MotorCommand b = fresh.Update(Level(), cmd, 0);
  REQUIRE(a.power == b.power);
}

TEST_CASE("Tuned stabiliser settles a 10 deg roll step within 1 s without oscillation", "[stabiliser][closed_loop]") {
  const StepResult r = RunStep(TunedGains().stabiliser, Axis::kRoll, 10.0 * kDeg, 4.0);
  INFO("overshoot " << r.overshoot << " settle " << r.settle_s << " s");
  REQUIRE(r.overshoot < 0.02);
  REQUIRE(r.settle_s < 0.6);                    // inside 5 % (measured 0.42 s)
  REQUIRE(r.max_after < 0.01);                  // from 1 s on it stays inside 1 %
  REQUIRE(std::abs(r.height_change_m) < 0.05);  // tilt compensation keeps the height
}

TEST_CASE("Tuned stabiliser: yaw and height steps", "[stabiliser][closed_loop]") {
  const StepResult yaw = RunStep(TunedGains().stabiliser, Axis::kYaw, 30.0 * kDeg, 4.0);
  INFO("yaw overshoot " << yaw.overshoot << " settle " << yaw.settle_s);
  REQUIRE(yaw.overshoot < 0.08);  // measured 0
  REQUIRE(yaw.settle_s < 1.5);    // measured 0.84 s
  const StepResult h = RunStep(TunedGains().stabiliser, Axis::kHeight, 1.0, 6.0);
  INFO("height overshoot " << h.overshoot << " settle " << h.settle_s);
  REQUIRE(h.overshoot < 0.05);  // measured 0
  REQUIRE(h.settle_s < 2.5);    // measured 1.73 s
}

TEST_CASE("Paper stabiliser on the same model: stable, about 1 s, height sags", "[stabiliser][closed_loop]") {
  // Documents what Table 1 does under our reading (docs/control.md), not a requirement
  // of good flight: the attitude loops are stable and well damped but slower, and with
  // no tilt compensation and a slow height cascade a 10 deg tilt costs height.
  const StepResult r = RunStep(PaperGains().stabiliser, Axis::kRoll, 10.0 * kDeg, 6.0, 2.0);
  INFO("overshoot " << r.overshoot << " settle " << r.settle_s << " s, height " << r.height_change_m);
  REQUIRE(r.overshoot < 0.05);        // measured 0.7 %
  REQUIRE(r.settle_s < 2.0);          // measured 1.05 s
  REQUIRE(r.max_after < 0.03);        // from 2 s on, inside 3 %
  REQUIRE(r.height_change_m < -0.2);  // measured -0.65 m after 6 s
  const StepResult h = RunStep(PaperGains().stabiliser, Axis::kHeight, 2.0, 30.0);
  INFO("height overshoot " << h.overshoot << " settle " << h.settle_s);
  REQUIRE(h.overshoot < 0.05);
  REQUIRE(h.settle_s > 10.0);  // slow: it takes about 20 s to come near, then creeps
  REQUIRE(std::abs(h.height_change_m - 2.0) < 0.2);
}

TEST_CASE("Stabiliser rejects bad parameters", "[stabiliser]") {
  StabiliserParams p;
  p.rate_hz = 0.0;
  REQUIRE_THROWS_AS(Stabiliser(p), boomerang::ParamError);
  StabiliserParams q;
  q.hover_power = 1.5;
  REQUIRE_THROWS_AS(Stabiliser(q), boomerang::ParamError);
  StabiliserParams r;
  r.roll_rate.integral_limit = -1.0;
  REQUIRE_THROWS_AS(Stabiliser(r), boomerang::ParamError);
}

#include "nav/control/mixer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>

using namespace boomerang::nav;
using Catch::Matchers::WithinAbs;

namespace {

MixerParams Params(TorqueModel model) {
  MixerParams p;
  p.torque_model = model;
  if (model == TorqueModel::kQuadratic) p.torque_coefficient = 1.891e-9;  // the airframe's kQ2
  return p;
}

void RequireWrench(const BodyWrench& got, const BodyWrench& want, double tol) {
  REQUIRE_THAT(got.thrust_n, WithinAbs(want.thrust_n, tol));
  REQUIRE_THAT(got.torque_B.x(), WithinAbs(want.torque_B.x(), tol));
  REQUIRE_THAT(got.torque_B.y(), WithinAbs(want.torque_B.y(), tol));
  REQUIRE_THAT(got.torque_B.z(), WithinAbs(want.torque_B.z(), tol));
}

}  // namespace

TEST_CASE("Motor model signs follow the FLU convention", "[mixer]") {
  const MixerParams p;
  // Motor 0 alone: front-right, CCW. Its thrust at (+x,-y) gives torque (y f, -x f) =
  // (-, -); its CCW reaction is clockwise seen from above: -z.
  const BodyWrench w = MotorWrench(p, {0.5, 0.0, 0.0, 0.0});
  REQUIRE(w.thrust_n > 0.0);
  REQUIRE(w.torque_B.x() < 0.0);
  REQUIRE(w.torque_B.y() < 0.0);
  REQUIRE(w.torque_B.z() < 0.0);
  // Motor 2 alone: front-left, CW: (+, -, +).
  const BodyWrench w2 = MotorWrench(p, {0.0, 0.0, 0.5, 0.0});
  REQUIRE(w2.torque_B.x() > 0.0);
  REQUIRE(w2.torque_B.y() < 0.0);
  REQUIRE(w2.torque_B.z() > 0.0);
  // Equal powers: no torque, thrust 4 kT rpm^2.
  const BodyWrench h = MotorWrench(p, {0.7, 0.7, 0.7, 0.7});
  REQUIRE_THAT(h.torque_B.norm(), WithinAbs(0.0, 1e-12));
  REQUIRE_THAT(h.thrust_n, WithinAbs(4.0 * p.thrust_coefficient * std::pow(0.7 * p.max_rpm, 2), 1e-9));
}

TEST_CASE("Default airframe hovers at power 1/sqrt(2) (thrust-to-weight 2)", "[mixer]") {
  const Mixer m;
  REQUIRE_THAT(m.UniformThrust(std::sqrt(0.5)), WithinAbs(1.38 * 9.80665, 2e-3));
  REQUIRE_THAT(m.UniformThrust(1.0), WithinAbs(2.0 * 1.38 * 9.80665, 4e-3));
}

TEST_CASE("Mixer inverse: MotorWrench(MixWrench(w)) == w", "[mixer]") {
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    const MixerParams p = Params(model);
    const Mixer m(p);
    for (double thrust : {9.0, 13.5, 16.0}) {
      for (double tx : {-0.3, 0.0, 0.25}) {
        for (double ty : {-0.25, 0.0, 0.3}) {
          for (double tz : {-0.03, 0.0, 0.02}) {
            const BodyWrench want{thrust, Eigen::Vector3d(tx, ty, tz)};
            const WrenchMix mix = m.MixWrench(want);
            INFO("model " << static_cast<int>(model) << " T " << thrust << " tau " << want.torque_B.transpose());
            REQUIRE(mix.roll_pitch_scale == 1.0);
            REQUIRE_FALSE(mix.yaw_limited);
            REQUIRE_FALSE(mix.thrust_limited);
            RequireWrench(MotorWrench(p, mix.power), want, 1e-9);
          }
        }
      }
    }
  }
}

TEST_CASE("Wrench mixer: a positive torque raises the motors on the side it lifts", "[mixer]") {
  const Mixer m;
  const double t = 13.5;
  const MotorPowers roll = m.MixWrench({t, Eigen::Vector3d(0.1, 0, 0)}).power;
  // Positive torque about +x lifts the left (+y) side: motors 1 and 2.
  REQUIRE(roll[1] > roll[0]);
  REQUIRE(roll[2] > roll[3]);
  const MotorPowers pitch = m.MixWrench({t, Eigen::Vector3d(0, 0.1, 0)}).power;
  // Positive torque about +y lifts the rear (-x): motors 1 and 3, nose down.
  REQUIRE(pitch[1] > pitch[0]);
  REQUIRE(pitch[3] > pitch[2]);
  const MotorPowers yaw = m.MixWrench({t, Eigen::Vector3d(0, 0, 0.02)}).power;
  // Positive yaw (CCW seen from above) needs more reaction from the CW props 2 and 3.
  REQUIRE(yaw[2] > yaw[0]);
  REQUIRE(yaw[3] > yaw[1]);
}

TEST_CASE("Additive mixer adds or subtracts by motor position", "[mixer]") {
  const Mixer m;
  const MotorPowers p = m.MixAdditive(0.5, 0.1, 0.0, 0.0);
  REQUIRE(p == MotorPowers{0.4, 0.6, 0.6, 0.4});                                     // roll: left (+y) motors up
  REQUIRE(m.MixAdditive(0.5, 0.0, 0.1, 0.0) == MotorPowers{0.4, 0.6, 0.4, 0.6});     // pitch: rear up
  REQUIRE(m.MixAdditive(0.5, 0.0, 0.0, 0.1) == MotorPowers{0.4, 0.4, 0.6, 0.6});     // yaw: CW up
  REQUIRE(m.MixAdditive(0.95, 0.1, 0.0, 0.0) == MotorPowers{0.85, 1.0, 1.0, 0.85});  // clamped
  // The additive signs produce torques of the same sign as the command.
  const BodyWrench w = MotorWrench(m.params(), m.MixAdditive(0.7, 0.02, -0.03, 0.04));
  REQUIRE(w.torque_B.x() > 0.0);
  REQUIRE(w.torque_B.y() < 0.0);
  REQUIRE(w.torque_B.z() > 0.0);
}

TEST_CASE("Saturation keeps roll/pitch first, then yaw, then collective", "[mixer]") {
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    const MixerParams p = Params(model);
    const Mixer m(p);
    const double f_max = m.MaxMotorThrust();
    INFO("model " << static_cast<int>(model));

    SECTION("collective near full: torques kept, collective gives way") {
      const BodyWrench want{4.0 * f_max - 0.5, Eigen::Vector3d(0.5, -0.3, 0.02)};
      const WrenchMix mix = m.MixWrench(want);
      const BodyWrench got = MotorWrench(p, mix.power);
      REQUIRE(mix.thrust_limited);
      REQUIRE(mix.roll_pitch_scale == 1.0);
      REQUIRE_FALSE(mix.yaw_limited);
      REQUIRE(got.thrust_n < want.thrust_n);
      REQUIRE_THAT(got.torque_B.x(), WithinAbs(want.torque_B.x(), 1e-9));
      REQUIRE_THAT(got.torque_B.y(), WithinAbs(want.torque_B.y(), 1e-9));
      REQUIRE_THAT(got.torque_B.z(), WithinAbs(want.torque_B.z(), 1e-9));
    }
    SECTION("collective near zero: yaw kept by raising the collective") {
      const BodyWrench want{0.2, Eigen::Vector3d(0.0, 0.0, 0.02)};
      const WrenchMix mix = m.MixWrench(want);
      const BodyWrench got = MotorWrench(p, mix.power);
      REQUIRE(mix.thrust_limited);
      REQUIRE_FALSE(mix.yaw_limited);
      REQUIRE(got.thrust_n > want.thrust_n);
      REQUIRE_THAT(got.torque_B.z(), WithinAbs(0.02, 1e-9));
      REQUIRE_THAT(got.torque_B.head<2>().norm(), WithinAbs(0.0, 1e-9));
    }
    SECTION("large roll and yaw: roll kept in full, yaw cut") {
      // Roll alone takes almost the whole range of thrust difference.
      const double tx_max = 2.0 * f_max * std::abs(p.p_BM[0].y());
      const BodyWrench want{13.5, Eigen::Vector3d(0.95 * tx_max, 0.0, 0.2)};
      const WrenchMix mix = m.MixWrench(want);
      const BodyWrench got = MotorWrench(p, mix.power);
      REQUIRE(mix.roll_pitch_scale == 1.0);
      REQUIRE(mix.yaw_limited);
      REQUIRE_THAT(got.torque_B.x(), WithinAbs(want.torque_B.x(), 1e-9));
      REQUIRE(got.torque_B.z() > 0.0);
      REQUIRE(got.torque_B.z() < want.torque_B.z());
      for (double pw : mix.power) REQUIRE((pw >= 0.0 && pw <= 1.0));
    }
    SECTION("impossible roll/pitch: scaled down along its own direction, no yaw") {
      const BodyWrench want{13.5, Eigen::Vector3d(4.0, -2.0, 0.05)};
      const WrenchMix mix = m.MixWrench(want);
      const BodyWrench got = MotorWrench(p, mix.power);
      REQUIRE(mix.roll_pitch_scale < 1.0);
      REQUIRE(mix.roll_pitch_scale > 0.0);
      REQUIRE_THAT(got.torque_B.x() / got.torque_B.y(), WithinAbs(-2.0, 1e-9));
      REQUIRE_THAT(got.torque_B.x(), WithinAbs(4.0 * mix.roll_pitch_scale, 1e-9));
      // The full range of differential thrust is used: some motor at 0, some at full.
      double lo = 1.0, hi = 0.0;
      for (double pw : mix.power) {
        lo = std::min(lo, pw);
        hi = std::max(hi, pw);
      }
      REQUIRE_THAT(lo, WithinAbs(0.0, 1e-6));  // power ~ sqrt(thrust): rounding shows as 1e-8
      REQUIRE_THAT(hi, WithinAbs(1.0, 1e-9));
    }
  }
}

TEST_CASE("Mixer rejects bad parameters", "[mixer]") {
  MixerParams p;
  p.spin[0] = 0;
  REQUIRE_THROWS_AS(Mixer(p), boomerang::ParamError);
  MixerParams q;
  q.max_rpm = 0.0;
  REQUIRE_THROWS_AS(Mixer(q), boomerang::ParamError);
  MixerParams r;
  r.spin = {+1, -1, +1, -1};  // diagonal pairs spinning opposite ways: yaw not separable
  REQUIRE_THROWS_AS(Mixer(r), boomerang::ParamError);
}

TEST_CASE("Fast path equals the full priority solve on unsaturated wrenches", "[mixer]") {
  // A fixed 64-bit LCG: reproducible, and this binary does not link the rig's Rng.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    const MixerParams p = Params(model);
    const Mixer m(p);
    int unsaturated = 0;
    for (int n = 0; n < 2000; ++n) {
      const BodyWrench want{uniform(2.0, 25.0),
                            Eigen::Vector3d(uniform(-0.6, 0.6), uniform(-0.6, 0.6), uniform(-0.05, 0.05))};
      const WrenchMix full = m.MixWrenchPrioritised(want);
      if (full.roll_pitch_scale != 1.0 || full.yaw_limited || full.thrust_limited) continue;
      ++unsaturated;
      const WrenchMix fast = m.MixWrench(want);
      INFO("model " << static_cast<int>(model) << " T " << want.thrust_n << " tau " << want.torque_B.transpose());
      REQUIRE(fast.roll_pitch_scale == 1.0);
      REQUIRE_FALSE(fast.yaw_limited);
      REQUIRE_FALSE(fast.thrust_limited);
      for (int i = 0; i < boomerang::msgs::kMotorCount; ++i) {
        REQUIRE_THAT(fast.power[i], WithinAbs(full.power[i], 1e-12));
      }
      RequireWrench(MotorWrench(p, fast.power), want, 1e-9);
    }
    REQUIRE(unsaturated > 500);  // the sample mostly stays inside the motor limits
  }
}

TEST_CASE("The yaw solve started at the last call's root gives the same mix", "[mixer]") {
  // The stabiliser hands each call the previous one's yaw_lambda; a start anywhere,
  // even outside the feasible range or not a number, must not change the answer.
  const MixerParams p = Params(TorqueModel::kLinear);
  const Mixer m(p);
  const double f_max = m.MaxMotorThrust();
  double last = 0.0;
  for (int n = 0; n < 200; ++n) {
    // A slowly turning command, as from one control step to the next.
    const double s = 0.05 * n;
    const BodyWrench want{13.5 + 2.0 * std::sin(s),
                          Eigen::Vector3d(0.2 * std::cos(s), -0.15 * std::sin(s), 0.03 * std::sin(0.7 * s))};
    const WrenchMix cold = m.MixWrench(want);
    INFO("step " << n);
    REQUIRE_FALSE(cold.yaw_limited);
    for (double start : {last, cold.yaw_lambda, -4.0 * f_max, 4.0 * f_max, std::nan("")}) {
      const WrenchMix warm = m.MixWrench(want, start);
      INFO("start " << start);
      REQUIRE_FALSE(warm.yaw_limited);
      REQUIRE_THAT(warm.yaw_lambda, WithinAbs(cold.yaw_lambda, 1e-9));
      for (int i = 0; i < boomerang::msgs::kMotorCount; ++i) {
        REQUIRE_THAT(warm.power[i], WithinAbs(cold.power[i], 1e-12));
      }
    }
    // The priority solve reports the same yaw direction thrust.
    REQUIRE_THAT(m.MixWrenchPrioritised(want).yaw_lambda, WithinAbs(cold.yaw_lambda, 1e-9));
    last = cold.yaw_lambda;
  }
}

TEST_CASE("Saturated wrenches still get the priority solve", "[mixer]") {
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    const Mixer m(Params(model));
    const double f_max = m.MaxMotorThrust();
    for (const BodyWrench& want :
         {BodyWrench{4.0 * f_max - 0.5, Eigen::Vector3d(0.5, -0.3, 0.02)},
          BodyWrench{0.2, Eigen::Vector3d(0.0, 0.0, 0.02)}, BodyWrench{13.5, Eigen::Vector3d(4.0, -2.0, 0.05)}}) {
      const WrenchMix fast = m.MixWrench(want);
      const WrenchMix full = m.MixWrenchPrioritised(want);
      REQUIRE(fast.power == full.power);
      REQUIRE(fast.roll_pitch_scale == full.roll_pitch_scale);
      REQUIRE(fast.thrust_limited == full.thrust_limited);
      REQUIRE(fast.yaw_limited == full.yaw_limited);
    }
  }
}

TEST_CASE("At the roll/pitch limit the fast path's check agrees with the priority solve", "[mixer]") {
  // MixWrench decides "roll/pitch in full" without RollPitchScale's divisions; right at
  // the limit, where that decision can go either way by an ulp, both must still agree.
  for (TorqueModel model : {TorqueModel::kLinear, TorqueModel::kQuadratic}) {
    const Mixer m(Params(model));
    for (const Eigen::Vector3d& dir :
         {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.6, -0.8, 0.0), Eigen::Vector3d(-0.3, 0.95, 0.0)}) {
      auto wrench = [&](double s) { return BodyWrench{13.5, s * dir + Eigen::Vector3d(0.0, 0.0, 0.01)}; };
      double lo = 0.0, hi = 100.0;  // k = 1 at lo, < 1 at hi
      for (int it = 0; it < 200 && std::nextafter(lo, hi) < hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (m.MixWrenchPrioritised(wrench(mid)).roll_pitch_scale == 1.0 ? lo : hi) = mid;
      }
      double s = lo;
      for (int k = 0; k < 4; ++k) s = std::nextafter(s, 0.0);
      for (int k = 0; k < 9; ++k, s = std::nextafter(s, 200.0)) {
        const WrenchMix fast = m.MixWrench(wrench(s));
        const WrenchMix full = m.MixWrenchPrioritised(wrench(s));
        INFO("model " << static_cast<int>(model) << " scale " << s);
        REQUIRE(fast.roll_pitch_scale == full.roll_pitch_scale);
        REQUIRE(fast.thrust_limited == full.thrust_limited);
        for (int i = 0; i < boomerang::msgs::kMotorCount; ++i) {
          REQUIRE_THAT(fast.power[i], WithinAbs(full.power[i], 1e-12));
        }
      }
    }
  }
}

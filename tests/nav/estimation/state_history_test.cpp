#include "nav/estimation/state_history.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

namespace boomerang::nav {
namespace {

KinematicState At(msgs::TimeNs t, double x, double vx, double yaw) {
  KinematicState s;
  s.t = t;
  s.p_W = Eigen::Vector3d(x, 0, 0);
  s.v_W = Eigen::Vector3d(vx, 0, 0);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return s;
}

TEST_CASE("StateHistory interpolates, extrapolates and wraps", "[history]") {
  StateHistory h;
  for (int i = 0; i < 10; ++i) h.Push(At(i * 100, i * 1.0, 10.0, i * 0.1));
  const KinematicState mid = h.Interpolate(250);
  CHECK(mid.p_W.x() == Approx(2.5));
  CHECK(mid.q_WB.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()))) < 1e-12);
  // Before the oldest: extrapolate with its velocity (10 m/s for 1e-7 s).
  CHECK(h.Interpolate(-100).p_W.x() == Approx(-1e-6));
  CHECK(h.Interpolate(900).p_W.x() == Approx(9.0));

  for (int i = 10; i < StateHistory::kCapacity + 50; ++i) h.Push(At(i * 100, i * 1.0, 10.0, 0.0));
  CHECK(h.size() == StateHistory::kCapacity);
  CHECK(h.oldest().t == 50 * 100);
  CHECK(h.newest().t == (StateHistory::kCapacity + 49) * 100);
  CHECK(h.Interpolate(12345).p_W.x() == Approx(123.45));

  h.Shift(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 2, 0), Eigen::Quaterniond::Identity());
  CHECK(h.Interpolate(12345).p_W.x() == Approx(124.45));
  CHECK(h.oldest().v_W.y() == 2.0);
}

TEST_CASE("StateHistory shifts keep past and future entries consistent", "[history]") {
  // Reference: a plain list that applies every shift to every entry, as the filter means it.
  std::vector<KinematicState> ref;
  StateHistory h;
  std::uint64_t state = 12345;
  auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  auto random_q = [&uniform]() {
    return Eigen::Quaterniond(Eigen::AngleAxisd(
        uniform(-3.0, 3.0), Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized()));
  };
  auto check = [&](msgs::TimeNs t) {
    // The reference interpolation: the same Blend on the shifted entries.
    KinematicState want;
    if (t <= ref.front().t || t >= ref.back().t) {
      const KinematicState& e = t <= ref.front().t ? ref.front() : ref.back();
      want = e;
      want.t = t;
      want.p_W = e.p_W + e.v_W * msgs::ToSeconds(t - e.t);
    } else {
      std::size_t i = 0;
      while (ref[i + 1].t <= t) ++i;
      want = StateHistory::Blend(ref[i], ref[i + 1], t);
    }
    const KinematicState got = h.Interpolate(t);
    REQUIRE(got.t == want.t);
    REQUIRE((got.p_W - want.p_W).norm() < 1e-9);
    REQUIRE((got.v_W - want.v_W).norm() < 1e-9);
    REQUIRE(got.q_WB.angularDistance(want.q_WB) < 1e-9);
  };
  for (int n = 0; n < 1000; ++n) {
    KinematicState s;
    s.t = n * 100;
    s.p_W = Eigen::Vector3d(uniform(-50, 50), uniform(-50, 50), uniform(0, 100));
    s.v_W = Eigen::Vector3d(uniform(-5, 5), uniform(-5, 5), uniform(-2, 2));
    s.q_WB = random_q();
    h.Push(s);
    ref.push_back(s);
    if (ref.size() > static_cast<std::size_t>(StateHistory::kCapacity)) ref.erase(ref.begin());
    if (n % 3 == 0) {
      const Eigen::Vector3d dp(uniform(-2, 2), uniform(-2, 2), uniform(-1, 1));
      const Eigen::Vector3d dv(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5));
      const Eigen::Quaterniond dq = n % 2 == 0 ? random_q() : Eigen::Quaterniond::Identity();
      h.Shift(dp, dv, dq);
      for (KinematicState& e : ref) {
        e.p_W += dp;
        e.v_W += dv;
        e.q_WB = (dq * e.q_WB).normalized();
      }
    }
    if (n % 7 == 0) {
      REQUIRE(h.size() == static_cast<int>(ref.size()));
      REQUIRE(h.newest_t() == ref.back().t);
      const KinematicState oldest = h.oldest();
      REQUIRE((oldest.p_W - ref.front().p_W).norm() < 1e-9);
      REQUIRE(oldest.q_WB.angularDistance(ref.front().q_WB) < 1e-9);
      const KinematicState newest = h.newest();
      REQUIRE((newest.v_W - ref.back().v_W).norm() < 1e-9);
      check(ref.front().t - 250);
      check(ref.back().t + 250);
      check(static_cast<msgs::TimeNs>(uniform(static_cast<double>(ref.front().t), static_cast<double>(ref.back().t))));
      check(ref[ref.size() / 2].t);
    }
  }
  // Clear forgets the running correction: a new entry reads back exactly as pushed.
  h.Clear();
  KinematicState s;
  s.t = 5;
  s.p_W = Eigen::Vector3d(1.25, -2.5, 3.0);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  h.Push(s);
  REQUIRE(h.newest().p_W == s.p_W);
  REQUIRE((h.newest().q_WB.coeffs() - s.q_WB.coeffs()).norm() < 1e-15);
}

}  // namespace
}  // namespace boomerang::nav

#include "nav/integrity/motor_monitor.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace boomerang;

namespace {
constexpr msgs::TimeNs kStepNs = 2'000'000;  // the stabiliser's 500 Hz

// Flies `seconds` with the powers `power(t_s)` gives; returns when the monitor first
// judged a motor failing (-1: never) and which.
template <class Power>
std::pair<double, int> Fly(nav::MotorMonitor& m, double seconds, Power power, bool flying = true) {
  double first = -1.0;
  for (msgs::TimeNs t = 0; t <= static_cast<msgs::TimeNs>(seconds * 1e9); t += kStepNs) {
    msgs::MotorCommand c;
    c.t_sample = t;
    c.power = power(msgs::ToSeconds(t));
    m.Observe(c, flying);
    if (m.failing() && first < 0) first = msgs::ToSeconds(t);
  }
  return {first, m.failing_motor()};
}
}  // namespace

TEST_CASE("Motor monitor: an even share, and manoeuvres, are healthy", "[integrity]") {
  nav::MotorMonitor m({});
  const auto seen = Fly(m, 60.0, [](double t) {
    // A roll doublet every 3 s for 0.4 s: one pair at full power, the other near idle.
    const bool kick = std::fmod(t, 3.0) >= 1.5 && std::fmod(t, 3.0) < 1.9;
    const double d = kick ? 0.45 : 0.0;
    return std::array<double, 4>{0.55 + d, 0.55 - d, 0.55 + d, 0.55 - d};
  });
  CHECK(seen.first < 0);
  CHECK_FALSE(m.failing());
}

TEST_CASE("Motor monitor: one motor asked for 30 % more, steadily, is failing", "[integrity]") {
  nav::MotorMonitorParams p;  // 15 % over the others, 2 s
  nav::MotorMonitor m(p);
  const auto seen = Fly(m, 10.0, [](double t) {
    const double weak = t >= 3.0 ? 0.70 : 0.54;
    return std::array<double, 4>{0.54, 0.54, weak, 0.54};
  });
  CHECK(seen.second == 2);
  // The 1 s average passes 15 % over the others (0.621) ln(0.16 / 0.079) = 0.71 s after the
  // step; the verdict comes 2 s later.
  CHECK(seen.first == Approx(5.71).margin(0.02));
}

TEST_CASE("Motor monitor: 10 % more is within a healthy quad's spread, on the ground nothing counts", "[integrity]") {
  nav::MotorMonitor mild({});
  CHECK(Fly(mild, 20.0, [](double) { return std::array<double, 4>{0.5, 0.55, 0.5, 0.5}; }).first < 0);
  nav::MotorMonitor ground({});
  CHECK(Fly(
            ground, 20.0,
            [](double) {
              return std::array<double, 4>{0.0, 0.9, 0.0, 0.0};
            },
            false)
            .first < 0);
  nav::MotorMonitorParams off;
  off.enabled = false;
  nav::MotorMonitor disabled(off);
  CHECK(Fly(disabled, 20.0, [](double) { return std::array<double, 4>{0.5, 0.9, 0.5, 0.5}; }).first < 0);
}

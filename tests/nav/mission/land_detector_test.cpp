#include "nav/mission/land_detector.h"

#include <catch2/catch.hpp>
#include <limits>

using namespace boomerang;

namespace {
constexpr msgs::TimeNs kStepNs = 10'000'000;  // 100 Hz, the autopilot's rate
constexpr double kNoCap = std::numeric_limits<double>::infinity();

msgs::NavEstimate At(double z, double vz) {
  msgs::NavEstimate e;
  e.p_WB.z() = z;
  e.v_WB.z() = vz;
  return e;
}
}  // namespace

TEST_CASE("Standing on the ground: contact, the cap ramps to zero, maybe landed with low thrust, landed after confirm",
          "[mission][land_detector]") {
  nav::LandDetectorParams p;  // touchdown 0.3 m, 0.3 m/s, confirm 0.5 s, ramp 1 s
  nav::LandDetector d(p);
  const double setpoint = -0.5, target = -0.3;  // the descent ramp has gone below the ground
  msgs::TimeNs t = 0;
  const nav::LandDetection& first = d.Update(At(0.0, 0.0), setpoint, target, false, t);
  CHECK(first.ground_contact);
  CHECK(first.max_thrust_ratio == 1.0);  // the cap starts at hover thrust
  CHECK_FALSE(first.maybe_landed);       // the motors still hold the weight
  for (int i = 0; i < 50; ++i) d.Update(At(0.0, 0.0), setpoint, target, false, t += kStepNs);
  CHECK(d.Update(At(0.0, 0.0), setpoint, target, false, t += kStepNs).max_thrust_ratio == Approx(0.49));
  // The thrust falls below half the hover thrust: maybe landed, and landed 0.5 s later.
  int steps_to_landed = 0;
  while (!d.Update(At(0.0, 0.0), setpoint, target, true, t += kStepNs).landed) {
    CHECK(d.Update(At(0.0, 0.0), setpoint, target, true, t).maybe_landed);
    ++steps_to_landed;
    REQUIRE(steps_to_landed < 1000);
  }
  CHECK(steps_to_landed == 50);
}

TEST_CASE("Descending in the air is no ground contact, a slow height loop's lag is none without low thrust",
          "[mission][land_detector]") {
  nav::LandDetector d(nav::LandDetectorParams{});
  msgs::TimeNs t = 0;
  // Sinking at 1 m/s, 5 m up, the setpoint 1.5 m below: not slow, so no contact.
  const nav::LandDetection& falling = d.Update(At(5.0, -1.0), 3.5, -0.3, true, t);
  CHECK_FALSE(falling.ground_contact);
  CHECK(falling.max_thrust_ratio == kNoCap);
  // Hovering 5 m up with the setpoint far below (a slow loop lagging): contact by the
  // held-up test, so the cap ramps; but the motors still lift, so not maybe landed.
  const nav::LandDetection& lagging = d.Update(At(5.0, 0.0), -0.5, -0.3, false, t += kStepNs);
  CHECK(lagging.ground_contact);
  CHECK_FALSE(lagging.maybe_landed);
  // Moving again ends the contact and lifts the cap.
  CHECK(d.Update(At(4.0, -0.5), -0.5, -0.3, false, t += kStepNs).max_thrust_ratio == kNoCap);
}

TEST_CASE("Reset starts a descent afresh", "[mission][land_detector]") {
  nav::LandDetector d(nav::LandDetectorParams{});
  msgs::TimeNs t = 0;
  for (int i = 0; i < 30; ++i) d.Update(At(0.0, 0.0), -0.5, -0.3, true, t += kStepNs);
  d.Reset();
  const nav::LandDetection& again = d.Update(At(0.0, 0.0), -0.5, -0.3, true, t += kStepNs);
  CHECK(again.max_thrust_ratio == 1.0);  // the ramp starts over
  CHECK_FALSE(again.landed);
}

TEST_CASE("The land detector checks its params", "[mission][land_detector]") {
  nav::LandDetectorParams p;
  p.touchdown_thrust_ramp_s = 0.0;
  CHECK_THROWS_AS(nav::LandDetector(p), ParamError);
}

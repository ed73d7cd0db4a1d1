#include "nav/mission/lost_position_guard.h"

#include <catch2/catch.hpp>

using namespace boomerang;
using msgs::NavHealthState;
using msgs::NavState;
using nav::LostAction;

namespace {
constexpr msgs::TimeNs kSecond = 1'000'000'000;
}

TEST_CASE("Lost guard: healthy or degraded, it never acts", "[mission][lost]") {
  nav::LostPositionGuard guard({});
  for (int s = 0; s < 300; ++s) {
    CHECK(guard.Update(s % 2 ? NavHealthState::kHealthy : NavHealthState::kDegraded, NavState::kReturn, s * kSecond) ==
          LostAction::kNone);
  }
}

TEST_CASE("Lost guard: climbs, waits, and lands when no fix comes", "[mission][lost]") {
  nav::LostPositionGuardParams p;  // climb 20 m, wait 30 s
  nav::LostPositionGuard guard(p);
  CHECK(guard.Update(NavHealthState::kLost, NavState::kReturn, 100 * kSecond) == LostAction::kClimb);
  CHECK(guard.reacquiring());
  for (int s = 101; s < 130; ++s)
    CHECK(guard.Update(NavHealthState::kLost, NavState::kReturn, s * kSecond) == LostAction::kNone);
  CHECK(guard.Update(NavHealthState::kLost, NavState::kReturn, 130 * kSecond) == LostAction::kLand);
  // Once it has decided to land, nothing more.
  CHECK(guard.Update(NavHealthState::kLost, NavState::kDescend, 131 * kSecond) == LostAction::kNone);
}

TEST_CASE("Lost guard: with a camera that cannot give a fix it lands at once", "[mission][lost]") {
  nav::LostPositionGuard blind({});
  CHECK(blind.Update(NavHealthState::kDegraded, NavState::kReturn, 10 * kSecond, false) == LostAction::kNone);
  CHECK(blind.Update(NavHealthState::kLost, NavState::kReturn, 11 * kSecond, false) == LostAction::kLandBlind);
  CHECK(blind.Update(NavHealthState::kLost, NavState::kDescend, 12 * kSecond, false) == LostAction::kNone);
  // The camera failing during the wait ends it.
  nav::LostPositionGuard waiting({});
  CHECK(waiting.Update(NavHealthState::kLost, NavState::kReturn, 10 * kSecond) == LostAction::kClimb);
  CHECK(waiting.Update(NavHealthState::kLost, NavState::kReturn, 15 * kSecond) == LostAction::kNone);
  CHECK(waiting.Update(NavHealthState::kLost, NavState::kReturn, 16 * kSecond, false) == LostAction::kLandBlind);
}

TEST_CASE("Lost guard: a fix within the wait resumes the mission", "[mission][lost]") {
  nav::LostPositionGuard guard({});
  CHECK(guard.Update(NavHealthState::kLost, NavState::kOutbound, 10 * kSecond) == LostAction::kClimb);
  CHECK(guard.Update(NavHealthState::kDegraded, NavState::kOutbound, 20 * kSecond) == LostAction::kResume);
  CHECK_FALSE(guard.reacquiring());
  // Lost again later: a fresh wait.
  CHECK(guard.Update(NavHealthState::kLost, NavState::kReturn, 100 * kSecond) == LostAction::kClimb);
  CHECK(guard.Update(NavHealthState::kLost, NavState::kReturn, 120 * kSecond) == LostAction::kNone);
}

TEST_CASE("Lost guard: not in a jam hold, nor when off", "[mission][lost]") {
  nav::LostPositionGuard guard({});
  for (int s = 0; s < 100; ++s)
    CHECK(guard.Update(NavHealthState::kLost, NavState::kHold, s * kSecond) == LostAction::kNone);
  nav::LostPositionGuardParams off;
  off.enabled = false;
  nav::LostPositionGuard disabled(off);
  for (int s = 0; s < 100; ++s)
    CHECK(disabled.Update(NavHealthState::kLost, NavState::kReturn, s * kSecond) == LostAction::kNone);
}

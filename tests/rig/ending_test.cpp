#include "rig/ending.h"

#include <catch2/catch.hpp>

using boomerang::rig::ClassifyEnding;
using boomerang::rig::LandingDecision;

TEST_CASE("Ending: home within the radius, whatever was decided", "[rig][ending]") {
  const Eigen::Vector2d home(100, 50);
  LandingDecision wind{"wind", 200.0, Eigen::Vector2d(103, 50)};
  CHECK(ClassifyEnding(Eigen::Vector2d(104, 50), home, 5.0, wind).kind == "home");
  CHECK(ClassifyEnding(Eigen::Vector2d(104, 50), home, 5.0, {}).kind == "home");
  CHECK(ClassifyEnding(Eigen::Vector2d(106, 50), home, 5.0, {}).kind == "fly_away");
}

TEST_CASE("Ending: short when a failsafe chose the place, with the distance from the decision", "[rig][ending]") {
  const Eigen::Vector2d home(0, 0);
  const LandingDecision wind{"wind", 321.5, Eigen::Vector2d(300, 40)};
  const auto e = ClassifyEnding(Eigen::Vector2d(330, 80), home, 5.0, wind);
  CHECK(e.kind == "short");
  CHECK(e.reason == "wind");
  CHECK(e.decided_at_s == 321.5);
  CHECK(e.from_decision_m == Approx(50.0));
}

TEST_CASE("Ending: landing 'home' far from home is a fly-away", "[rig][ending]") {
  // The nav believed it was over the take-off point: no failsafe chose this place.
  const LandingDecision home_decision{"home", 400.0, Eigen::Vector2d(60, 0)};
  const auto e = ClassifyEnding(Eigen::Vector2d(60, 0), Eigen::Vector2d(0, 0), 5.0, home_decision);
  CHECK(e.kind == "fly_away");
  CHECK(e.reason.empty());
}

TEST_CASE("Ending: a fall nothing chose is a crash, not a fly-away, one after a failsafe's decision stays short",
          "[rig][ending]") {
  const Eigen::Vector2d home(0, 0);
  CHECK(ClassifyEnding(Eigen::Vector2d(400, 0), home, 5.0, {}, true).kind == "crashed");
  CHECK(ClassifyEnding(Eigen::Vector2d(400, 0), home, 5.0, {}, false).kind == "fly_away");
  const LandingDecision motor{"motor", 80.0, Eigen::Vector2d(395, 0)};
  const auto e = ClassifyEnding(Eigen::Vector2d(400, 0), home, 5.0, motor, true);
  CHECK(e.kind == "short");
  CHECK(e.reason == "motor");
  CHECK(e.from_decision_m == Approx(5.0));
  // Flying 'home' to the wrong place and falling there: still nothing chose it.
  const LandingDecision home_decision{"home", 400.0, Eigen::Vector2d(60, 0)};
  CHECK(ClassifyEnding(Eigen::Vector2d(60, 0), home, 5.0, home_decision, true).kind == "crashed");
}

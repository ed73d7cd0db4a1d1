#include "nav/localization/map_localizer.h"

#include <catch2/catch.hpp>

#include "tests/nav/localization/synthetic_features.h"

using namespace boomerang::nav;

TEST_CASE("A map fix puts the predicted position and heading back on the map", "[nav][localization]") {
  const Eigen::Vector2d truth_p(-240.0, 515.0);
  const double truth_yaw = 0.7;
  const auto ground = test::ScatteredFeatures(400, truth_p, 120.0, 11);
  const GridMap map = test::MapOf(ground);
  // The estimate is 6 m and 2 degrees off: the frame, projected with it, is misplaced
  // by the same rigid motion (about the predicted position).
  const Eigen::Vector2d error(4.0, -4.5);
  const double yaw_error = 0.035;
  const Eigen::Vector2d p_pred = truth_p + error;
  const auto frame = test::Misplaced(ground, truth_p, yaw_error, error);
  MapLocalizer localizer;
  const PositionFix fix = localizer.Localize(frame, map, p_pred, truth_yaw + yaw_error, 3.0, 1);
  REQUIRE(fix.accepted);
  CHECK((fix.p_W - truth_p).norm() < 0.01);
  CHECK(fix.yaw_rad == Approx(truth_yaw).margin(1e-4));
  CHECK(std::sqrt(fix.cov(0, 0)) >= localizer.params().min_position_sigma_m);
  CHECK(fix.yaw_sigma_rad >= localizer.params().min_yaw_sigma_rad);
}

TEST_CASE("No map fix over ground the map does not hold", "[nav][localization]") {
  const GridMap map = test::MapOf(test::ScatteredFeatures(300, {0.0, 0.0}, 100.0, 12));
  const auto elsewhere = test::ScatteredFeatures(300, {0.0, 0.0}, 100.0, 13);  // other descriptors
  MapLocalizer localizer;
  const PositionFix fix = localizer.Localize(elsewhere, map, {0.0, 0.0}, 0.0, 2.0, 1);
  CHECK_FALSE(fix.accepted);
  CHECK_FALSE(fix.reason.empty());
}

TEST_CASE("The gate widens with the prediction's uncertainty", "[nav][localization]") {
  const auto ground = test::ScatteredFeatures(300, {0.0, 0.0}, 100.0, 14);
  const GridMap map = test::MapOf(ground);
  const Eigen::Vector2d error(25.0, 0.0);  // beyond the least gate of 12 m
  const auto frame = test::Misplaced(ground, {0.0, 0.0}, 0.0, error);
  MapLocalizer localizer;
  CHECK_FALSE(localizer.Localize(frame, map, error, 0.0, 0.5, 1).accepted);
  const PositionFix wide = localizer.Localize(frame, map, error, 0.0, 6.0, 1);
  REQUIRE(wide.accepted);
  CHECK(wide.p_W.norm() < 0.01);
}

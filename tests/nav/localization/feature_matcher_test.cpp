#include "nav/localization/feature_matcher.h"

#include <catch2/catch.hpp>

#include "nav/mapping/hamming.h"
#include "tests/nav/localization/synthetic_features.h"

using namespace boomerang::nav;

TEST_CASE("MatchToMap finds each feature's own point within the gate", "[nav][localization]") {
  const auto truth = test::ScatteredFeatures(300, {100.0, -50.0}, 80.0, 1);
  const GridMap map = test::MapOf(truth);
  const auto frame = test::Misplaced(truth, {100.0, -50.0}, 0.0, {3.0, -2.0});
  std::vector<FeatureMatch> matches;
  MatchToMap(frame, map, MatchParams{.gate_radius_m = 6.0}, 1, matches);
  REQUIRE(matches.size() == truth.size());
  for (const FeatureMatch& m : matches) {
    CHECK(m.hamming == 0);
    CHECK((m.to - truth[static_cast<std::size_t>(m.query)].p_W).norm() < 1e-9);
  }
}

TEST_CASE("MatchToMap finds nothing beyond the gate", "[nav][localization]") {
  const auto truth = test::ScatteredFeatures(100, {0.0, 0.0}, 50.0, 2);
  const GridMap map = test::MapOf(truth);
  const auto frame = test::Misplaced(truth, {0.0, 0.0}, 0.0, {20.0, 0.0});
  std::vector<FeatureMatch> matches;
  MatchToMap(frame, map, MatchParams{.gate_radius_m = 5.0, .max_hamming = 0}, 1, matches);
  CHECK(matches.empty());
}

TEST_CASE("MatchToMap skips points first seen too recently", "[nav][localization]") {
  const auto truth = test::ScatteredFeatures(50, {0.0, 0.0}, 50.0, 3);
  const GridMap map = test::MapOf(truth, 40);
  std::vector<FeatureMatch> matches;
  MatchToMap(truth, map, {}, 40, matches);
  CHECK(matches.empty());
  MatchToMap(truth, map, {}, 41, matches);
  CHECK(matches.size() == truth.size());
}

TEST_CASE("The ratio test refuses a feature with two equally good candidates", "[nav][localization]") {
  auto truth = test::ScatteredFeatures(2, {0.0, 0.0}, 1.0, 4);
  truth[1].descriptor = truth[0].descriptor;  // repeated texture: two identical points
  truth[1].p_W = truth[0].p_W + Eigen::Vector2d(2.0, 0.0);
  std::vector<GroundFeature> query = {truth[0]};
  std::vector<FeatureMatch> matches;
  MatchToFeatures(query, truth, MatchParams{.gate_radius_m = 5.0, .ratio = 0.8}, matches);
  CHECK(matches.empty());
  MatchToFeatures(query, truth, MatchParams{.gate_radius_m = 5.0, .ratio = 1.0}, matches);
  CHECK(matches.size() == 1);
}

TEST_CASE("Matcher params out of range are refused", "[nav][localization]") {
  CHECK_THROWS_AS(boomerang::ValidateParams("match", MatchParams{.gate_radius_m = 0.0}), boomerang::ParamError);
  CHECK_THROWS_AS(boomerang::ValidateParams("match", MatchParams{.max_hamming = 300}), boomerang::ParamError);
  CHECK_THROWS_AS(boomerang::ValidateParams("match", MatchParams{.ratio = 1.5}), boomerang::ParamError);
}

TEST_CASE("HammingDistance counts the differing bits of two descriptors", "[nav][localization]") {
  std::array<std::uint8_t, 32> a{}, b{};
  CHECK(HammingDistance(a, b) == 0);
  b.fill(0xff);
  CHECK(HammingDistance(a, b) == 256);
  b.fill(0);
  b[0] = 0x01;   // word 0, lowest bit
  b[7] = 0x80;   // word 0, highest bit
  b[13] = 0x3c;  // word 1, four bits
  b[31] = 0xf0;  // word 3, four bits
  CHECK(HammingDistance(a, b) == 10);
  CHECK(HammingDistance(b, a) == 10);
  // The matcher (compiled with and without POPCNT) reports the same count it matched on.
  GroundFeature f;
  f.descriptor = b;
  GroundFeature g;
  g.descriptor = a;
  std::vector<FeatureMatch> matches;
  MatchToFeatures({f}, {g}, MatchParams{.gate_radius_m = 1.0, .max_hamming = 256}, matches);
  REQUIRE(matches.size() == 1);
  CHECK(matches[0].hamming == 10);
}

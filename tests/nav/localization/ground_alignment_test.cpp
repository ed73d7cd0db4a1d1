#include "nav/localization/ground_alignment.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

using namespace boomerang::nav;

namespace {
// Matches from points to their image under a similarity about `pivot`, plus outliers.
std::vector<FeatureMatch> Matches(int inliers, int outliers, double scale, double angle, const Eigen::Vector2d& shift,
                                  const Eigen::Vector2d& pivot) {
  cv::RNG rng(7);
  std::vector<FeatureMatch> out;
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  for (int i = 0; i < inliers + outliers; ++i) {
    FeatureMatch m;
    m.query = i;
    m.from = pivot + Eigen::Vector2d(rng.uniform(-60.0, 60.0), rng.uniform(-45.0, 45.0));
    const Eigen::Vector2d d = m.from - pivot;
    m.to = pivot + shift + Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    if (i >= inliers) m.to += Eigen::Vector2d(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0));
    out.push_back(m);
  }
  return out;
}
}  // namespace

TEST_CASE("AlignGround recovers a rotation and shift through 40 % outliers", "[nav][localization]") {
  const Eigen::Vector2d pivot(812.0, -377.0);  // far from the origin: the fit runs relative to the pivot
  const auto m = Matches(120, 80, 1.0, 0.05, {2.5, -1.5}, pivot);
  const GroundAlignment a = AlignGround(m, pivot, {});
  REQUIRE(a.accepted);
  CHECK(a.inliers >= 118);
  CHECK(a.angle_rad == Approx(0.05).margin(1e-4));
  CHECK(a.scale == Approx(1.0).margin(1e-4));
  CHECK((a.Apply(pivot) - (pivot + Eigen::Vector2d(2.5, -1.5))).norm() < 1e-3);
  CHECK(a.rms_m < 1e-3);
}

TEST_CASE("AlignGround is deterministic", "[nav][localization][determinism]") {
  const Eigen::Vector2d pivot(0.0, 0.0);
  const auto m = Matches(60, 60, 1.0, -0.02, {1.0, 1.0}, pivot);
  const GroundAlignment a = AlignGround(m, pivot, {});
  const GroundAlignment b = AlignGround(m, pivot, {});
  CHECK(a.inliers == b.inliers);
  CHECK(a.angle_rad == b.angle_rad);
  CHECK(a.translation == b.translation);
}

TEST_CASE("The quality test refuses a scale far from 1", "[nav][localization]") {
  const auto m = Matches(100, 0, 1.2, 0.0, {0.0, 0.0}, {0.0, 0.0});
  const GroundAlignment a = AlignGround(m, {0.0, 0.0}, {});
  CHECK(a.found);
  CHECK_FALSE(a.accepted);
  CHECK(a.reason == "scale off");
}

TEST_CASE("The quality test refuses too few inliers and too low a ratio", "[nav][localization]") {
  const auto few = Matches(8, 0, 1.0, 0.0, {0.0, 0.0}, {0.0, 0.0});
  CHECK_FALSE(AlignGround(few, {0.0, 0.0}, {}).accepted);
  const auto noisy = Matches(20, 200, 1.0, 0.0, {0.0, 0.0}, {0.0, 0.0});
  const GroundAlignment a = AlignGround(noisy, {0.0, 0.0}, {});
  CHECK_FALSE(a.accepted);
  CHECK(a.reason == "inlier ratio too low");
  CHECK_FALSE(AlignGround({}, {0.0, 0.0}, {}).found);
}

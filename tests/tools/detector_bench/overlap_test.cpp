#include "tools/detector_bench/overlap.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace boomerang::tools::detector_bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An ellipse with semi-axes (a, b) along x and y.
Ellipse Axes(cv::Point2d c, double a, double b) { return {c, cv::Matx22d(1.0 / (a * a), 0.0, 0.0, 1.0 / (b * b))}; }

std::vector<cv::KeyPoint> Grid(float size, cv::Point2f offset = {0, 0}) {
  std::vector<cv::KeyPoint> k;
  for (int y = 60; y < 460; y += 40) {
    for (int x = 60; x < 460; x += 40) k.emplace_back(x + offset.x, y + offset.y, size);
  }
  return k;
}

}  // namespace

TEST_CASE("Overlap error of circles: identical, disjoint, nested, and the lens", "[rig][detector_bench]") {
  const Ellipse a = Ellipse::Circle({0, 0}, 10);
  CHECK(OverlapError(a, a) == Approx(0.0).margin(1e-12));
  CHECK(OverlapError(a, Ellipse::Circle({25, 0}, 10)) == Approx(1.0));
  CHECK(OverlapError(a, Ellipse::Circle({0, 0}, 20)) == Approx(0.75));  // area 1 : 4
  // Two unit circles a radius apart: lens = 2 acos(1/2) - sqrt(3)/2.
  const double lens = 2.0 * std::acos(0.5) - std::sqrt(3.0) / 2.0;
  CHECK(OverlapError(Ellipse::Circle({0, 0}, 1), Ellipse::Circle({1, 0}, 1)) ==
        Approx(1.0 - lens / (2 * kPi - lens)).epsilon(1e-12));
}

TEST_CASE("Overlap error of ellipses, numerically, against closed forms", "[rig][detector_bench]") {
  // Two perpendicular ellipses (a, b) and (b, a) about one centre: the intersection is
  // 4 a b atan(b / a).
  for (const double ratio : {0.9, 0.7, 0.5}) {
    const double a = 10.0, b = 10.0 * ratio;
    const double inter = 4.0 * a * b * std::atan(b / a);
    const double expected = 1.0 - inter / (2.0 * kPi * a * b - inter);
    INFO("axis ratio " << ratio);
    CHECK(OverlapError(Axes({0, 0}, a, b), Axes({0, 0}, b, a)) == Approx(expected).margin(1e-3));
  }
  // A circle given as a not-quite-circle takes the numeric path; the closed form agrees.
  const Ellipse almost{{3, 1}, cv::Matx22d(1.0 / 100.0 * (1 + 1e-7), 1e-9, 1e-9, 1.0 / 100.0)};
  REQUIRE_FALSE(almost.IsCircle());
  for (const double dx : {0.0, 4.0, 9.0, 15.0}) {
    const Ellipse c = Ellipse::Circle({3 + dx, 1}, 8.0);
    INFO("dx " << dx);
    CHECK(OverlapError(almost, c) == Approx(OverlapError(Ellipse::Circle({3, 1}, 10.0), c)).margin(1e-3));
    CHECK(OverlapError(c, almost) == Approx(OverlapError(c, Ellipse::Circle({3, 1}, 10.0))).margin(1e-3));
  }
  // Affine invariance: a sheared pair has the overlap of the unsheared one.
  const cv::Matx22d A(1.0, 0.6, 0.0, 1.0), Ai = A.inv();
  const auto shear = [&](const Ellipse& e) {
    const cv::Vec2d c = A * cv::Vec2d(e.centre.x, e.centre.y);
    return Ellipse{{c[0], c[1]}, Ai.t() * e.M * Ai};
  };
  const Ellipse p = Ellipse::Circle({0, 0}, 10), q = Ellipse::Circle({6, 2}, 9);
  CHECK(OverlapError(shear(p), shear(q)) == Approx(OverlapError(p, q)).margin(1e-3));
}

TEST_CASE("Repeatability: identity, small and large shifts, scale, one to one", "[rig][detector_bench]") {
  const cv::Size size(512, 512);
  const cv::Matx33d I = cv::Matx33d::eye();
  const std::vector<cv::KeyPoint> a = Grid(10.0f);
  RepeatabilityResult r = Repeatability(a, a, I, size, size);
  CHECK(r.common_a == 100);
  CHECK(r.common_b == 100);
  CHECK(r.RepeatabilityPercent() == Approx(100.0));
  // Normalised to 30 px, a 2 px shift costs little; 20 px is no correspondence at all
  // (the 40 px grid keeps other points out of reach).
  CHECK(Repeatability(a, Grid(10.0f, {2, 0}), I, size, size).RepeatabilityPercent() == Approx(100.0));
  CHECK(Repeatability(a, Grid(10.0f, {20, 0}), I, size, size).RepeatabilityPercent() == Approx(0.0));

  // Zoom 1.5 about the centre: regions of the right size correspond, the same size does not
  // (area ratio 1 / 2.25 < 0.6), as for a detector without scale.
  const cv::Matx33d Z(1.5, 0, -128, 0, 1.5, -128, 0, 0, 1);
  std::vector<cv::KeyPoint> zoomed, same_size;
  for (const cv::KeyPoint& k : a) {
    const cv::Point2f p(1.5f * k.pt.x - 128.0f, 1.5f * k.pt.y - 128.0f);
    zoomed.emplace_back(p, 15.0f);
    same_size.emplace_back(p, 10.0f);
  }
  const RepeatabilityResult rz = Repeatability(a, zoomed, Z, size, size);
  CHECK(rz.common_a > 20);
  CHECK(rz.common_a < 100);  // the zoom pushes the outer ring out of the second image
  CHECK(rz.RepeatabilityPercent() == Approx(100.0));
  CHECK(Repeatability(a, same_size, Z, size, size).correspondences.empty());

  // One to one: two candidates for one region, one correspondence (the closer).
  const std::vector<cv::KeyPoint> one = {cv::KeyPoint(200, 200, 10)};
  const std::vector<cv::KeyPoint> two = {cv::KeyPoint(203, 200, 10), cv::KeyPoint(201, 200, 10)};
  const RepeatabilityResult r1 = Repeatability(one, two, I, size, size);
  REQUIRE(r1.correspondences.size() == 1);
  CHECK(r1.correspondences[0].b == 1);
  CHECK(r1.RepeatabilityPercent() == Approx(100.0));  // 1 / min(1, 2)
}

TEST_CASE("The common part keeps regions whose mapped region lies inside the other image", "[rig][detector_bench]") {
  const cv::Matx33d shift(1, 0, 100, 0, 1, 0, 0, 0, 1);  // a -> b: 100 px right
  const std::vector<cv::KeyPoint> a = {cv::KeyPoint(50, 50, 10), cv::KeyPoint(400, 50, 10), cv::KeyPoint(410, 50, 20)};
  const std::vector<cv::KeyPoint> b = {cv::KeyPoint(50, 50, 10), cv::KeyPoint(300, 50, 10)};
  const CommonPart part = FindCommonPart(a, b, shift, {512, 512}, {512, 512});
  // 400 + 100 + 5 <= 511.5 stays; 410 + 100 + 10 does not; b's (50, 50) maps back to -50.
  CHECK(part.a_common == std::vector<char>{1, 1, 0});
  CHECK(part.b_common == std::vector<char>{0, 1});
  CHECK(part.common_a == 2);
  CHECK(part.common_b == 1);
}

}  // namespace boomerang::tools::detector_bench

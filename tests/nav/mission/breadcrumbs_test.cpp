#include "nav/mission/breadcrumbs.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using boomerang::nav::Breadcrumbs;
using boomerang::nav::DistanceToSegment;

TEST_CASE("Breadcrumbs: one every spacing_m of the path", "[mission][breadcrumbs]") {
  Breadcrumbs b(5.0);
  for (int i = 0; i <= 1000; ++i) b.Add(Eigen::Vector2d(0.1 * i, 0.0));  // 100 m east
  REQUIRE(b.points().size() == 21);
  for (std::size_t i = 1; i < b.points().size(); ++i) {
    CHECK((b.points()[i] - b.points()[i - 1]).norm() == Approx(5.0).margin(0.1 + 1e-9));
  }
  CHECK_THROWS(Breadcrumbs(0.0));
}

TEST_CASE("Breadcrumbs: a straight leg thins to its ends, a corner keeps its corner", "[mission][breadcrumbs]") {
  Breadcrumbs b(1.0);
  for (int i = 0; i <= 100; ++i) b.Add(Eigen::Vector2d(i, 0.0));
  for (int i = 1; i <= 100; ++i) b.Add(Eigen::Vector2d(100.0, i));
  const auto line = b.Polyline(0.5);
  REQUIRE(line.size() == 3);
  CHECK(line[0] == Eigen::Vector2d(0, 0));
  CHECK(line[1] == Eigen::Vector2d(100, 0));
  CHECK(line[2] == Eigen::Vector2d(100, 100));
}

TEST_CASE("Breadcrumbs: a loop thins to a polygon within the tolerance of every point", "[mission][breadcrumbs]") {
  Breadcrumbs b(5.0);
  const double r = 100.0;
  for (int i = 0; i <= 720; ++i) {  // out 200 m, a full circle of 100 m radius, on 100 m
    const double t = i / 720.0;
    if (t < 0.25) {
      b.Add(Eigen::Vector2d(800.0 * t, 0.0));
    } else if (t < 0.75) {
      const double a = (t - 0.25) * 4.0 * std::numbers::pi;
      b.Add(Eigen::Vector2d(200.0 + r * std::sin(a), r - r * std::cos(a)));
    } else {
      b.Add(Eigen::Vector2d(200.0 + 400.0 * (t - 0.75), 0.0));
    }
  }
  const double tolerance = 3.0;
  const auto line = b.Polyline(tolerance);
  INFO(b.points().size() << " breadcrumbs, " << line.size() << " vertices");
  CHECK(line.size() < b.points().size() / 4);
  CHECK(line.size() > 10);  // the circle needs a vertex every ~50 m
  for (const Eigen::Vector2d& p : b.points()) {
    double nearest = 1e9;
    for (std::size_t i = 1; i < line.size(); ++i)
      nearest = std::min(nearest, DistanceToSegment(p, line[i - 1], line[i]));
    CHECK(nearest <= tolerance + 1e-9);
  }
  CHECK(line.front() == b.points().front());
  CHECK(line.back() == b.points().back());
}

TEST_CASE("DistanceToSegment: to the segment, its ends, and a degenerate one", "[mission][breadcrumbs]") {
  const Eigen::Vector2d a(0, 0), b(10, 0);
  CHECK(DistanceToSegment({5, 3}, a, b) == Approx(3.0));
  CHECK(DistanceToSegment({-3, 4}, a, b) == Approx(5.0));
  CHECK(DistanceToSegment({13, 4}, a, b) == Approx(5.0));
  CHECK(DistanceToSegment({3, 4}, a, a) == Approx(5.0));
}

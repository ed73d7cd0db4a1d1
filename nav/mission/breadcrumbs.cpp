#include "nav/mission/breadcrumbs.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace boomerang::nav {

Breadcrumbs::Breadcrumbs(double spacing_m) : spacing_m_(spacing_m) {
  if (!(spacing_m > 0.0)) throw std::invalid_argument("Breadcrumbs: spacing_m must be > 0");
  points_.reserve(1024);
}

void Breadcrumbs::Add(const Eigen::Vector2d& p) {
  if (points_.empty() || (p - points_.back()).norm() >= spacing_m_) points_.push_back(p);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + u * ab)).norm();
}

std::vector<Eigen::Vector2d> Breadcrumbs::Polyline(double tolerance_m) const {
  const std::size_t n = points_.size();
  if (n <= 2) return points_;
  std::vector<char> keep(n, 0);
  keep.front() = keep.back() = 1;
  // A stack of spans instead of recursion: a long flight has thousands of points.
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    std::size_t worst_i = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = DistanceToSegment(points_[i], points_[first], points_[last]);
      if (d > worst) {
        worst = d;
        worst_i = i;
      }
    }
    if (worst > tolerance_m) {
      keep[worst_i] = 1;
      spans.push_back({first, worst_i});
      spans.push_back({worst_i, last});
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(points_[i]);
  }
  return out;
}

}  // namespace boomerang::nav

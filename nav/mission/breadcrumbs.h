#pragma once
// The path flown, as the nav estimated it: a point each time the estimate has moved
// spacing_m from the last, so the return can go back over ground the camera mapped
// (mission.return_route: retrace, for a flight the pilot flew rather than a planned
// route). Thinned to a polyline (Douglas-Peucker) when the return starts.
#include <Eigen/Core>
#include <vector>

namespace boomerang::nav {

class Breadcrumbs {
 public:
  // spacing_m > 0: the distance between dropped points.
  explicit Breadcrumbs(double spacing_m);

  // The estimate now; the first call drops the first point.
  void Add(const Eigen::Vector2d& p);
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

  // The points thinned so no dropped point lies further than tolerance_m from the line
  // (Douglas-Peucker, iterative), first and last kept, in flight order.
  std::vector<Eigen::Vector2d> Polyline(double tolerance_m) const;

 private:
  double spacing_m_;
  std::vector<Eigen::Vector2d> points_;
};

// Distance from p to the segment a-b, m.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace boomerang::nav

#include "nav/control/stick_shaping.h"

#include <algorithm>
#include <cmath>

namespace boomerang::nav {

double ShapeStick(double v, const StickShapingParams& p) {
  const double x = std::clamp(v, -1.0, 1.0);
  const double magnitude = std::abs(x);
  if (magnitude <= p.deadband) return 0.0;
  const double d = std::copysign((magnitude - p.deadband) / (1.0 - p.deadband), x);
  return (1.0 - p.expo) * d + p.expo * d * d * d;
}

double UnshapeStick(double command, const StickShapingParams& p) {
  const double c = std::clamp(command, -1.0, 1.0);
  if (c == 0.0) return 0.0;
  // Solve (1 - e) u + e u^3 = |c| for u in (0, 1]: increasing and convex on [0, 1], so
  // Newton from u = 1 (at or above the root) falls monotonically onto it.
  const double target = std::abs(c);
  double u = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double f = (1.0 - p.expo) * u + p.expo * u * u * u - target;
    const double df = (1.0 - p.expo) + 3.0 * p.expo * u * u;
    const double step = f / df;
    u -= step;
    if (std::abs(step) < 1e-15) break;
  }
  u = std::clamp(u, 0.0, 1.0);
  return std::copysign(p.deadband + (1.0 - p.deadband) * u, c);
}

}  // namespace boomerang::nav

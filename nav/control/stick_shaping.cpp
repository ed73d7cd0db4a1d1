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

}  // namespace boomerang::nav

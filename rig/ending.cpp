#include "rig/ending.h"

#include <cmath>

namespace boomerang::rig {

Ending ClassifyEnding(const Eigen::Vector2d& end_W, const Eigen::Vector2d& home_W, double success_radius_m,
                      const LandingDecision& decision, bool crashed) {
  Ending e;
  if ((end_W - home_W).norm() <= success_radius_m) {
    e.kind = "home";
  } else if (!decision.reason.empty() && decision.reason != "home") {
    e.kind = "short";
    e.reason = decision.reason;
    e.decided_at_s = decision.t_s;
    e.from_decision_m = std::round(1e4 * (end_W - decision.p_W).norm()) / 1e4;
  } else if (crashed) {
    e.kind = "crashed";
  } else {
    e.kind = "fly_away";
  }
  return e;
}

}  // namespace boomerang::rig

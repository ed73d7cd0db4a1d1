#pragma once
// Where a flight ended, judged by the rig (summary.json's and results.jsonl's `ending`):
//   home      within the scenario's success_radius_m of the take-off point;
//   short     elsewhere, where the flight software chose to land: a failsafe or the
//             mission's own plan (its reason: wind, jam_hold, time_limit, route_end,
//             no_route, command_loss), with the distance from where it decided;
//   crashed   the vehicle fell away from home where nothing had chosen to land it (a
//             fault the airframe cannot fly through: a dead motor, a gyro gone wrong);
//   fly_away  anything else that ended away from home: the vehicle landed or timed out
//             where nothing chose to put it (usually where it wrongly believed home was).
// A crash after a failsafe's decision to land stays `short` (outcome crashed says how the
// descent ended).
// `outcome` (landed, crashed, timeout, aborted) says how it ended; this says where.
#include <Eigen/Core>
#include <string>

namespace boomerang::rig {

// The first time the flight software decided to land somewhere: the mission's reason (or
// the flight controller's command-loss failsafe) and the true position at that moment.
struct LandingDecision {
  std::string reason;  // empty: none was made
  double t_s = -1.0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // truth, world frame
};

struct Ending {
  std::string kind;               // home, short, crashed, fly_away
  std::string reason;             // short: why it landed there; empty otherwise
  double decided_at_s = -1.0;     // short: when it decided
  double from_decision_m = -1.0;  // short: horizontal distance from the decision point to the end, m
};

// end_W and home_W are truth, world frame; the decision's reason `home` never makes a
// short landing (it lands short of home only by error: a fly-away).
Ending ClassifyEnding(const Eigen::Vector2d& end_W, const Eigen::Vector2d& home_W, double success_radius_m,
                      const LandingDecision& decision, bool crashed = false);

}  // namespace boomerang::rig

#pragma once
// The synthetic pilot (issue 19; docs/pilot.md): a seeded, random but plausible outbound
// flight for Monte Carlo trials, planned once when the trial starts and played as a stick
// timeline, so it is an ordinary input: same scenario and seed, same sticks, same hash.
//
//   take-off:  altitude mode, full throttle to 20 m (the wind carries it: altitude mode
//              holds the height, not the place); position mode, on up to a cruise height
//              drawn in the altitude band;
//   legs:      until path_length_m is flown: a turn by a heading change drawn with a
//              standard deviation of turniness x 90 deg, at turn_rate_dps while flying on
//              (a curve), a straight of the rest of the leg's drawn length at its drawn
//              speed, now and then a climb or sink to a new height in the band, now and
//              then (half of the legs at turniness 1) a full loop of a drawn radius;
//              every leg, and 100 m more straight on after it, inside the area (a leg
//              that would leave it turns toward the area's centre instead);
//   the end:   the pilot flies on along the last leg for 15 s (the jammer meets it, when
//              jammer_at_end), lets go (position mode holds), and 30 s after the path's
//              end hands the vehicle to the mission (the mode switch to auto).
//
// A human's part: each stick move comes reaction_lag_s x U(0.5, 1.5) after the plan's
// moment, and roll and pitch carry a tremor (an Ornstein-Uhlenbeck process of stick_noise
// and stick_noise_tau_s). The rows are sampled every 0.25 s and played with linear
// interpolation (a thumb's 0.25 s ramps).
#include <Eigen/Core>
#include <vector>

#include "nav/control/manual_control_params.h"
#include "rig/base/rng.h"
#include "rig/pilot/pilot_params.h"
#include "rig/pilot/stick_timeline.h"

namespace boomerang::rig {

struct PilotPlan {
  std::vector<StickRow> rows;
  double path_end_s = 0.0;              // when the planned path's length has been flown
  std::vector<Eigen::Vector2d> path_W;  // the planned track (world frame, a point a second)
  int loops = 0;                        // how many loops the plan flies
};

// home_W: the take-off point (world frame), home_yaw_rad: the heading on the ground (ENU).
// Throws BadInput when the area is empty or does not hold the take-off point, or is too
// small for the legs.
PilotPlan PlanPilotFlight(const PilotModelParams& params, const nav::ManualControlParams& manual,
                          const Eigen::Vector2d& home_W, double home_yaw_rad, Rng rng);

}  // namespace boomerang::rig

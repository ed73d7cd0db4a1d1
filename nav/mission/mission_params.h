#pragma once
// What the drone is asked to do: take off, fly a route, react to jamming, come home, land.
#include <Eigen/Core>
#include <vector>

namespace boomerang::nav {

struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m: x east, y north of the take-off point; z height above it
  double hold_s = 0.0;                            // time to stay once reached, s (>= 0)
};

enum class EndAction { kLand, kReturnAndLand };  // after the last waypoint
enum class JamAction { kContinue, kHold, kReturnHome };
// How kReturnHome flies back: retrace the outbound waypoints already passed (over the
// mapped corridor, where the camera can localise), or straight home (on odometry where
// the map has no coverage).
enum class ReturnRoute { kRetrace, kDirect };

struct MissionParams {
  double takeoff_height_m = 10.0;          // m above take-off, > 0
  double climb_speed_mps = 2.0;            // height-setpoint ramp on take-off, > 0
  double descent_speed_mps = 1.0;          // height-setpoint ramp when landing, > 0
  // Below this estimated height the landing ramp slows to land_speed_mps (PX4's
  // MPC_LAND_ALT2 and MPC_LAND_SPEED), so the ground never comes at the full descent
  // speed. m, >= 0; 0 = off, the default: without GPS the last metres are flown on
  // inertial dead reckoning, and 5 m at 0.7 m/s moved the landing 0.25 m further from
  // home at the median of 52 Monte Carlo trials (two beyond 5 m). The touchdown is safe
  // without it (clip-aware filter, land detector on thrust).
  double land_slow_height_m = 0.0;
  double land_speed_mps = 0.7;             // m/s, > 0; never faster than descent_speed_mps
  double acceptance_radius_m = 1.0;        // waypoint reached within this horizontal distance, > 0
  double acceptance_height_m = 1.0;        // ... and this vertical distance, > 0
  std::vector<Waypoint> route;             // outbound waypoints, in order
  EndAction end_action = EndAction::kLand;
  JamAction on_jam = JamAction::kHold;
  ReturnRoute return_route = ReturnRoute::kRetrace;
  // Over home, hold this long before the descent (the map fixes settle on the take-off
  // point), s, >= 0.
  double home_hold_s = 5.0;
  double jam_confirm_s = 2.0;              // GPS fix and RC link both lost this long => jammed, s
  double jam_hold_s = 60.0;                // with kHold: hold this long, then land where it is, s
  double touchdown_height_m = 0.3;         // below this (estimated) the drone is near the ground, m
  double touchdown_speed_mps = 0.3;        // ... and slower than this vertically
  double touchdown_confirm_s = 0.5;        // ... for this long => motors off, landed
  // Also landed: the height setpoint this far below the estimate while the vehicle no
  // longer descends (the ground holds it up, whatever the barometer says), m, > 0.
  double touchdown_setpoint_gap_m = 1.0;
  // On ground contact (slower than touchdown_speed_mps where the ground would stop the
  // vehicle: at the ground, or held up that far above the setpoint) the collective's cap
  // falls from the hover thrust to zero over this long, s, > 0. So a slow height loop
  // (the paper's) cannot keep the vehicle skating over the ground at hover thrust
  // (PX4 cuts the thrust at ground contact); in the air the descent it starts ends
  // the contact, and the cap goes.
  double touchdown_thrust_ramp_s = 1.0;
  double max_mission_s = 600.0;            // the nav aborts (lands in place) past this, s
};

}  // namespace boomerang::nav

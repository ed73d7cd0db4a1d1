#pragma once
// What the drone is asked to do: take off, fly a route, react to jamming, come home, land.
#include <Eigen/Core>
#include <vector>

#include "nav/mission/fault_failsafe_params.h"
#include "nav/mission/headway_guard_params.h"
#include "nav/mission/land_detector_params.h"
#include "nav/mission/lost_position_guard_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m: x east, y north of the take-off point; z height above it
  double hold_s = 0.0;                            // time to stay once reached, s

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position_m", p_W, "m", Range::Any());
    a->Required("position_m", "a waypoint needs position_m: [x, y, height]");
    a->Visit("hold_s", hold_s, "s", Range::NonNegative());
  }
};

enum class EndAction { kLand, kReturnAndLand };  // after the last waypoint
enum class JamAction { kContinue, kHold, kReturnHome };
// How kReturnHome flies back: retrace the outbound waypoints already passed (over the
// mapped corridor, where the camera can localise; for a flight the pilot flew, the path
// flown as the nav estimated it), or straight home (on odometry where the map has no
// coverage).
enum class ReturnRoute { kRetrace, kDirect };

inline const EnumNames<EndAction> kEndActionNames = {{"land", EndAction::kLand},
                                                     {"return_and_land", EndAction::kReturnAndLand}};
inline const EnumNames<JamAction> kJamActionNames = {
    {"continue", JamAction::kContinue}, {"hold", JamAction::kHold}, {"return_home", JamAction::kReturnHome}};
inline const EnumNames<ReturnRoute> kReturnRouteNames = {{"retrace", ReturnRoute::kRetrace},
                                                         {"direct", ReturnRoute::kDirect}};

struct MissionParams {
  double takeoff_height_m = 10.0;  // m above take-off
  double climb_speed_mps = 2.0;    // height-setpoint ramp on take-off
  double descent_speed_mps = 1.0;  // height-setpoint ramp when landing
  // Below this estimated height the landing ramp slows to land_speed_mps (PX4's
  // MPC_LAND_ALT2 and MPC_LAND_SPEED), so the ground never comes at the full descent
  // speed. m; 0 = off, the default: without GPS the last metres are flown on
  // inertial dead reckoning, and 5 m at 0.7 m/s moved the landing 0.25 m further from
  // home at the median of 52 Monte Carlo trials (two beyond 5 m). The touchdown is safe
  // without it (clip-aware filter, land detector on thrust).
  double land_slow_height_m = 0.0;
  double land_speed_mps = 0.7;  // m/s; never faster than descent_speed_mps
  // A landing short of home for want of a position (the lost-position and the wind
  // failsafes: sensors and motors sound) comes down this fast to an estimated
  // short_descent_slow_height_m, then at descent_speed_mps: every second of the descent
  // is a second of drift on an unsupported estimate or with the wind (PX4's
  // MPC_Z_VEL_MAX_DN above MPC_LAND_ALT1). m/s and m; a speed at or under
  // descent_speed_mps turns it off.
  double short_descent_speed_mps = 2.5;
  double short_descent_slow_height_m = 15.0;
  double acceptance_radius_m = 1.0;  // waypoint reached within this horizontal distance
  double acceptance_height_m = 1.0;  // ... and this vertical distance
  std::vector<Waypoint> route;       // outbound waypoints, in order
  EndAction end_action = EndAction::kLand;
  JamAction on_jam = JamAction::kHold;
  ReturnRoute return_route = ReturnRoute::kRetrace;
  // Retracing a flight the pilot flew: a breadcrumb every retrace_spacing_m of the
  // estimated path (a corner is within half of it of one), thinned when the return
  // starts until no breadcrumb is further than retrace_tolerance_m from the polyline flown
  // back (a loop of 100 m radius keeps a vertex every 50 m or so), m.
  double retrace_spacing_m = 1.0;
  double retrace_tolerance_m = 3.0;
  // Over home, hold this long before the descent (the map fixes settle on the take-off
  // point), s.
  double home_hold_s = 5.0;
  // GPS fix and RC link both lost this long => jammed; the RC link alone lost this long
  // while the pilot flies => the return (PX4's NAV_RCL_ACT = return), s.
  double jam_confirm_s = 2.0;
  double jam_hold_s = 60.0;      // with kHold: hold this long, then land where it is, s
  LandDetectorParams land;       // the touchdown test (its keys sit beside these)
  double max_mission_s = 600.0;  // the nav aborts (lands in place) past this, s
  HeadwayGuardParams headway;    // the wind-beyond-authority failsafe (`headway:`)
  LostPositionGuardParams lost;  // the lost-position failsafe (`lost:`)
  FaultFailsafeParams faults;    // the sensor and motor failsafes (`faults:`)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("takeoff_height_m", takeoff_height_m, "m", Range::Positive());
    a->Visit("climb_speed_mps", climb_speed_mps, "m/s", Range::Positive());
    a->Visit("descent_speed_mps", descent_speed_mps, "m/s", Range::Positive());
    a->Visit("land_slow_height_m", land_slow_height_m, "m", Range::NonNegative());
    a->Visit("land_speed_mps", land_speed_mps, "m/s", Range::Positive());
    a->Visit("short_descent_speed_mps", short_descent_speed_mps, "m/s", Range::Between(0, 10));
    a->Visit("short_descent_slow_height_m", short_descent_slow_height_m, "m", Range::NonNegative());
    a->Visit("acceptance_radius_m", acceptance_radius_m, "m", Range::Positive());
    a->Visit("acceptance_height_m", acceptance_height_m, "m", Range::Positive());
    a->Items("route", route);
    a->Enum("end_action", end_action, kEndActionNames);
    a->Enum("on_jam", on_jam, kJamActionNames);
    a->Enum("return_route", return_route, kReturnRouteNames);
    a->Visit("retrace_spacing_m", retrace_spacing_m, "m", Range::Positive());
    a->Visit("retrace_tolerance_m", retrace_tolerance_m, "m", Range::Positive());
    a->Visit("home_hold_s", home_hold_s, "s", Range::NonNegative());
    a->Visit("jam_confirm_s", jam_confirm_s, "s", Range::NonNegative());
    a->Visit("jam_hold_s", jam_hold_s, "s", Range::NonNegative());
    a->Inline(land);
    a->Visit("max_mission_s", max_mission_s, "s", Range::Positive());
    a->Section("headway", headway);
    a->Section("lost", lost);
    a->Section("faults", faults);
  }
};

}  // namespace boomerang::nav

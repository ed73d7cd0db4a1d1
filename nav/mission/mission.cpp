#include "nav/mission/mission.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace boomerang::nav {

namespace {
// How far past the touchdown gap the landing setpoint may sink below the estimate, m.
constexpr double kTouchdownGapMarginM = 0.5;
}  // namespace

using msgs::NavState;

Mission::Mission(const MissionParams& params)
    : params_((ValidateParams("mission", params), params)), land_(params.land), breadcrumbs_(params.retrace_spacing_m) {
  events_.reserve(32);
}

void Mission::Transition(NavState to, msgs::TimeNs t, std::string reason) {
  if (to == out_.state) return;
  events_.push_back({t, out_.state, to, std::move(reason)});
  out_.state = to;
  reached_t_ = -1;
}

void Mission::FlyTo(const Eigen::Vector3d& p_W) {
  out_.destination_W = p_W;
  out_.destination_W.z() = std::min(p_W.z(), max_height_m_) + climb_m_;
}

void Mission::ClimbBy(double climb_m) {
  if (out_.state != NavState::kDescend) out_.destination_W.z() += climb_m - climb_m_;
  climb_m_ = climb_m;
}

void Mission::Note(msgs::TimeNs t, std::string reason) {
  events_.push_back({t, out_.state, out_.state, std::move(reason)});
}

void Mission::LimitHeight(double max_height_m) {
  max_height_m_ = max_height_m;
  if (out_.state != NavState::kDescend) out_.destination_W.z() = std::min(out_.destination_W.z(), max_height_m);
}

void Mission::LandShort(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason, msgs::LandingReason why) {
  if (out_.state == NavState::kDescend || out_.state == NavState::kLanded || out_.state == NavState::kIdle) return;
  FlyTo(Eigen::Vector3d(est.p_WB.x(), est.p_WB.y(), out_.destination_W.z()));
  StartDescent(est, t, std::move(reason), why);
}

Eigen::Vector3d Mission::FromHome(const Eigen::Vector3d& p_H) const {
  return {home_W_.x() + p_H.x(), home_W_.y() + p_H.y(), p_H.z()};
}

void Mission::Start(msgs::TimeNs t, const Eigen::Vector2d& home_W) {
  home_W_ = home_W;
  start_t_ = t;
  out_.motors_enabled = true;
  out_.height_setpoint_m = 0.0;
  FlyTo(FromHome(Eigen::Vector3d(0.0, 0.0, params_.takeoff_height_m)));
  Transition(NavState::kTakeoff, t, "armed");
}

bool Mission::Reached(const msgs::NavEstimate& est) const {
  const Eigen::Vector2d d = (est.p_WB - out_.destination_W).head<2>();
  return d.norm() <= params_.acceptance_radius_m &&
         std::abs(est.p_WB.z() - out_.destination_W.z()) <= params_.acceptance_height_m;
}

void Mission::StartDescent(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason, msgs::LandingReason why) {
  landing_reason_ = why;
  // Land where the destination is (home, or the hold point); heights ramp down from here
  // to a little below the ground, so the vehicle settles on its legs instead of hovering.
  out_.destination_W.z() = -params_.land.touchdown_height_m;
  out_.height_setpoint_m = std::min(out_.height_setpoint_m, est.p_WB.z());
  land_.Reset();
  Transition(NavState::kDescend, t, std::move(reason));
}

void Mission::StartReturn(const msgs::NavEstimate& est, msgs::TimeNs t, std::string reason) {
  // The heights planned without a failsafe's climb (FlyTo adds it while it lasts).
  const double height = std::max(out_.destination_W.z(), est.p_WB.z()) - climb_m_;
  return_path_.clear();
  if (params_.return_route == ReturnRoute::kRetrace) PlanRetrace(height);
  return_path_.push_back(FromHome(Eigen::Vector3d(0.0, 0.0, height)));
  return_index_ = 0;
  home_reached_t_ = -1;
  FlyTo(return_path_[0]);
  Transition(NavState::kReturn, t, std::move(reason));
}

void Mission::PlanRetrace(double height) {
  if (!piloted_) {
    // The waypoints reached so far, last first, at the return height.
    const std::size_t passed = std::min(waypoint_, params_.route.size());
    for (std::size_t i = passed; i-- > 0;) {
      const Eigen::Vector3d w = params_.route[i].p_W;
      return_path_.push_back(FromHome(Eigen::Vector3d(w.x(), w.y(), height)));
    }
    return;
  }
  // The path flown, thinned, last first; without its ends (where the vehicle is, and the
  // take-off point, which the return ends on anyway).
  const std::vector<Eigen::Vector2d> flown = breadcrumbs_.Polyline(params_.retrace_tolerance_m);
  for (std::size_t i = flown.size(); i-- > 0;) {
    if (i == 0 || i + 1 == flown.size()) continue;
    return_path_.push_back(Eigen::Vector3d(flown[i].x(), flown[i].y(), height));
  }
}

void Mission::FollowPilot(const LinkState& link, const msgs::NavEstimate& est, msgs::TimeNs t) {
  const NavState s = out_.state;
  const bool manual = msgs::IsManual(s);
  if (!link.rc_link) {
    // The pilot's link alone gone (the GPS still good, or on_jam: continue): PX4's RC-loss
    // return. Both gone is the jammer's (DetectJamming) until it has decided.
    if (!manual || (!link.gps_fix && !jammed_)) {
      rc_lost_since_ = -1;
      return;
    }
    if (rc_lost_since_ < 0) rc_lost_since_ = t;
    if (msgs::ToSeconds(t - rc_lost_since_) >= params_.jam_confirm_s) {
      StartReturn(est, t, "RC lost while the pilot flew: returning home");
    }
    return;
  }
  rc_lost_since_ = -1;
  if (link.return_switch) {
    StartReturn(est, t, "pilot: return switch: returning home");
    return;
  }
  NavState to = s;
  switch (link.rc_mode) {
    case msgs::ManualMode::kStabilized:
      to = NavState::kStabilized;
      break;
    case msgs::ManualMode::kAltitude:
      to = NavState::kAltitude;
      break;
    case msgs::ManualMode::kPosition:
      to = NavState::kPosition;
      break;
    case msgs::ManualMode::kAuto:
      if (manual) StartReturn(est, t, "pilot: switched to auto: returning home");
      return;
  }
  if (to == s) return;
  piloted_ = true;
  Transition(to, t, std::string("pilot: ") + msgs::ToString(to) + " mode");
}

void Mission::DetectJamming(const LinkState& link, const msgs::NavEstimate& est, msgs::TimeNs t) {
  if (jammed_) return;
  if (link.gps_spoofed) {
    links_lost_since_ = t - msgs::FromSeconds(params_.jam_confirm_s);
  } else if (link.gps_fix || link.rc_link) {
    links_lost_since_ = -1;
    return;
  }
  if (links_lost_since_ < 0) links_lost_since_ = t;
  if (msgs::ToSeconds(t - links_lost_since_) < params_.jam_confirm_s) return;
  jammed_ = true;
  const char* what = link.gps_spoofed ? "GPS spoofed" : "GPS and RC lost";
  switch (params_.on_jam) {
    case JamAction::kContinue:
      break;
    case JamAction::kHold:
      FlyTo(Eigen::Vector3d(est.p_WB.x(), est.p_WB.y(), out_.destination_W.z()));
      hold_since_ = t;
      Transition(NavState::kHold, t, std::string("jammed: ") + what + ", holding on dead reckoning");
      break;
    case JamAction::kReturnHome:
      StartReturn(est, t,
                  std::string("jammed: ") + what + ", returning home" +
                      (params_.return_route == ReturnRoute::kDirect ? " directly"
                       : piloted_                                   ? " over the path flown"
                                                                    : " over the outbound route"));
      break;
  }
}

const MissionOutput& Mission::Update(const msgs::NavEstimate& est, const LinkState& link, msgs::TimeNs t, double dt_s) {
  const NavState s = out_.state;
  if (s == NavState::kIdle || s == NavState::kLanded) return out_;

  // Height setpoint: ramps towards the destination height at the climb/descent speed.
  const double target_z = out_.destination_W.z();
  const bool final_approach = s == NavState::kDescend && est.p_WB.z() < params_.land_slow_height_m;
  const bool short_for_a_position =
      landing_reason_ == msgs::LandingReason::kLost || landing_reason_ == msgs::LandingReason::kWind;
  const bool fast =
      s == NavState::kDescend && short_for_a_position && est.p_WB.z() > params_.short_descent_slow_height_m;
  const double down_speed = final_approach ? std::min(params_.land_speed_mps, params_.descent_speed_mps)
                            : fast         ? std::max(params_.short_descent_speed_mps, params_.descent_speed_mps)
                                           : params_.descent_speed_mps;
  const double up = params_.climb_speed_mps * dt_s, down = down_speed * dt_s;
  if (s == NavState::kDescend) {
    // Down until the ground stops the vehicle, whatever the barometer says: past the
    // destination the setpoint goes on sinking, to at most the touchdown gap (and a
    // margin) below the estimate, so the height loop gives up thrust on the ground and
    // the land detector sees it held up. It never climbs back.
    const double floor_z =
        std::min(target_z, est.p_WB.z() - params_.land.touchdown_setpoint_gap_m - kTouchdownGapMarginM);
    const double next = out_.height_setpoint_m - down;
    out_.height_setpoint_m = next >= floor_z ? next : std::min(out_.height_setpoint_m, floor_z);
  } else {
    out_.height_setpoint_m = std::clamp(target_z, out_.height_setpoint_m - down, out_.height_setpoint_m + up);
  }

  if (s != NavState::kDescend && msgs::ToSeconds(t - start_t_) > params_.max_mission_s) {
    StartDescent(est, t, "mission time limit reached: landing in place", msgs::LandingReason::kTimeLimit);
    return out_;
  }
  const bool before_return = s == NavState::kTakeoff || s == NavState::kOutbound || msgs::IsManual(s);
  if (before_return) {
    breadcrumbs_.Add(est.p_WB.head<2>());
    DetectJamming(link, est, t);
    if (out_.state == s) FollowPilot(link, est, t);
  }

  switch (out_.state) {
    case NavState::kTakeoff:
      if (Reached(est)) {
        if (params_.route.empty()) {
          StartDescent(est, t, "no route: landing", msgs::LandingReason::kNoRoute);
        } else {
          waypoint_ = 0;
          FlyTo(FromHome(params_.route[0].p_W));
          Transition(NavState::kOutbound, t, "take-off height reached");
        }
      }
      break;
    case NavState::kOutbound: {
      if (!Reached(est)) break;
      if (reached_t_ < 0) reached_t_ = t;
      if (msgs::ToSeconds(t - reached_t_) < params_.route[waypoint_].hold_s) break;
      ++waypoint_;
      reached_t_ = -1;
      if (waypoint_ < params_.route.size()) {
        FlyTo(FromHome(params_.route[waypoint_].p_W));
      } else if (params_.end_action == EndAction::kReturnAndLand) {
        StartReturn(est, t, "route complete: returning home");
      } else {
        StartDescent(est, t, "route complete: landing", msgs::LandingReason::kRouteEnd);
      }
      break;
    }
    case NavState::kHold:
      if (msgs::ToSeconds(t - hold_since_) >= params_.jam_hold_s) {
        StartDescent(est, t, "hold time over: landing in place", msgs::LandingReason::kJamHold);
      }
      break;
    case NavState::kReturn:
      if (!Reached(est)) break;
      if (return_index_ + 1 < return_path_.size()) {
        FlyTo(return_path_[++return_index_]);
        break;
      }
      if (home_reached_t_ < 0) home_reached_t_ = t;
      if (msgs::ToSeconds(t - home_reached_t_) >= params_.home_hold_s)
        StartDescent(est, t, "home reached: landing", msgs::LandingReason::kHome);
      break;
    case NavState::kStabilized:
    case NavState::kAltitude:
    case NavState::kPosition:
      // The sticks fly; the heights and the target follow the vehicle, so the return,
      // when it comes, starts from where the vehicle is.
      out_.destination_W =
          Eigen::Vector3d(est.p_WB.x(), est.p_WB.y(), std::min(est.p_WB.z(), max_height_m_) + climb_m_);
      out_.height_setpoint_m = est.p_WB.z();
      break;
    case NavState::kDescend: {
      const LandDetection& land = land_.Update(est, out_.height_setpoint_m, out_.destination_W.z(), link.low_thrust, t);
      out_.max_thrust_ratio = land.max_thrust_ratio;
      out_.maybe_landed = land.maybe_landed;
      if (land.landed) {
        out_.motors_enabled = false;
        out_.max_thrust_ratio = std::numeric_limits<double>::infinity();
        out_.maybe_landed = false;
        Transition(NavState::kLanded, t, "touchdown: motors off");
      }
      break;
    }
    default:
      break;
  }
  return out_;
}

}  // namespace boomerang::nav

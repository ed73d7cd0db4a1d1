#include "rig/flight_metrics.h"

#include <cmath>

namespace boomerang::rig {

namespace {
double Horizontal(const Eigen::Vector3d& v) { return v.head<2>().norm(); }
double Round(double v, double scale = 1e4) { return std::round(v * scale) / scale; }
}  // namespace

FlightMetrics::FlightMetrics(FlightMetricsParams params) : params_(params) {
  legs_.reserve(16);
  hold_xy_.reserve(4096);
}

void FlightMetrics::CloseLeg() {
  if (!in_leg_) return;
  leg_.end_s = last_t_;
  leg_.final_error_m = Horizontal(last_true_ - leg_.target);
  if (!hold_xy_.empty()) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : hold_xy_) mean += p;
    mean /= static_cast<double>(hold_xy_.size());
    for (const auto& p : hold_xy_) leg_.hold_max_wander_m = std::max(leg_.hold_max_wander_m, (p - mean).norm());
    hold_xy_.clear();
  }
  legs_.push_back(leg_);
  in_leg_ = false;
}

void FlightMetrics::Observe(const FlightSample& s) {
  const double t = msgs::ToSeconds(s.t);
  last_t_ = t;
  last_true_ = s.p_true;
  max_height_ = std::max(max_height_, s.p_true.z());
  const bool flying_mode = s.mode != msgs::NavState::kIdle && s.mode != msgs::NavState::kLanded;

  // Legs: stretches of one destination while the mission flies.
  if (in_leg_ && (!flying_mode || s.destination != leg_.target)) CloseLeg();
  if (!in_leg_ && flying_mode) {
    leg_ = Leg{};
    leg_.start_s = t;
    leg_.start = s.p_true;
    leg_.target = s.destination;
    leg_.length_m = Horizontal(s.destination - s.p_true);
    in_leg_ = true;
  }
  if (in_leg_) {
    const Eigen::Vector3d err = s.p_true - leg_.target;
    if (leg_.length_m > 1e-9) {
      const Eigen::Vector2d u = (leg_.target - leg_.start).head<2>() / leg_.length_m;
      leg_.max_progress_m = std::max(leg_.max_progress_m, (s.p_true - leg_.start).head<2>().dot(u));
    }
    if (Horizontal(err) > params_.settle_tolerance_m) leg_.last_outside_s = t;
    leg_.min_error_m = std::min(leg_.min_error_m, Horizontal(err));
    const Eigen::Vector3d nav_err = s.p_est_nav - leg_.target;
    if (leg_.length_m > 1e-9) {
      const Eigen::Vector2d u = (leg_.target - leg_.start).head<2>() / leg_.length_m;
      leg_.nav_max_progress_m = std::max(leg_.nav_max_progress_m, (s.p_est_nav - leg_.start).head<2>().dot(u));
    }
    if (Horizontal(nav_err) > params_.settle_tolerance_m) leg_.nav_last_outside_s = t;
    leg_.nav_final_error_m = Horizontal(nav_err);
    if (!leg_.settled_window && Horizontal(err) <= params_.hold_pos_tolerance_m &&
        std::abs(err.z()) <= params_.hold_alt_tolerance_m) {
      leg_.settled_window = true;
      leg_.hold_start_s = t;
    }
    if (leg_.settled_window) {
      leg_.hold_max_alt_error_m = std::max(leg_.hold_max_alt_error_m, std::abs(err.z()));
      leg_.hold_max_pos_error_m = std::max(leg_.hold_max_pos_error_m, Horizontal(err));
      hold_xy_.push_back(s.p_true.head<2>());
    }
  }

  // GPS loss: localisation error while the fix is gone.
  if (s.gps_fix) had_fix_ = true;
  // Without GPS from the start, it counts as lost from the take-off on.
  if (!s.gps_fix && !lost_fix_ && (had_fix_ || flying_mode)) {
    lost_fix_ = true;
    lost_at_s_ = t;
    lost_at_ = s.p_true;
  }
  if (lost_fix_ && !s.gps_fix && flying_mode) {
    // In the home frame, the one the nav flies in: its estimate relative to the take-off
    // point it believes in, against the truth relative to the true one. The absolute
    // error adds the GPS's own error at take-off (the map inherits the GPS's slowly
    // varying bias, and so does the nav's home).
    const double e = Horizontal(s.p_est_nav - s.p_true);
    const double e_abs = Horizontal(s.p_est - s.p_true);
    loc_sq_sum_ += e * e;
    loc_max_ = std::max(loc_max_, e);
    loc_last_ = e;
    loc_abs_sq_sum_ += e_abs * e_abs;
    loc_abs_max_ = std::max(loc_abs_max_, e_abs);
    ++loc_count_;
  }

  // Jamming declared by the nav, and the hold that follows.
  if (s.jammed && !jam_seen_) {
    jam_seen_ = true;
    jam_at_s_ = t;
  }
  if (s.mode == msgs::NavState::kHold) {
    if (!holding_) {
      holding_ = true;
      hold_point_ = s.destination;
      hold_start_s_ = t;
    }
    hold_drift_end_ = Horizontal(s.p_true - hold_point_);
    hold_drift_max_ = std::max(hold_drift_max_, hold_drift_end_);
    hold_est_error_end_ = Horizontal(s.p_est - s.p_true);
    hold_end_s_ = t;
  }
}

nlohmann::json FlightMetrics::Summary() {
  CloseLeg();
  nlohmann::json m;
  m["max_height_m"] = Round(max_height_);
  nlohmann::json legs = nlohmann::json::array();
  for (const Leg& l : legs_) {
    nlohmann::json j;
    j["start_s"] = Round(l.start_s);
    j["duration_s"] = Round(l.end_s - l.start_s);
    j["target_m"] = {Round(l.target.x()), Round(l.target.y()), Round(l.target.z())};
    j["length_m"] = Round(l.length_m);
    j["final_error_m"] = Round(l.final_error_m);
    if (l.length_m >= params_.min_step_length_m) {
      j["kind"] = "step";
      j["overshoot_pct"] = Round(std::max(0.0, l.max_progress_m - l.length_m) / l.length_m * 100.0);
      const bool settled = l.final_error_m <= params_.settle_tolerance_m;
      j["settled"] = settled;
      j["settling_time_s"] =
          settled ? nlohmann::json(Round(std::max(0.0, l.last_outside_s - l.start_s))) : nlohmann::json();
      j["min_error_m"] = Round(l.min_error_m);
      j["nav_overshoot_pct"] = Round(std::max(0.0, l.nav_max_progress_m - l.length_m) / l.length_m * 100.0);
      const bool nav_settled = l.nav_final_error_m <= params_.settle_tolerance_m;
      j["nav_settled"] = nav_settled;
      j["nav_settling_time_s"] =
          nav_settled ? nlohmann::json(Round(std::max(0.0, l.nav_last_outside_s - l.start_s))) : nlohmann::json();
    } else {
      j["kind"] = "hold";
    }
    if (l.settled_window) {
      j["hold_window_s"] = Round(l.end_s - l.hold_start_s);
      j["hold_max_alt_error_m"] = Round(l.hold_max_alt_error_m);
      j["hold_max_pos_error_m"] = Round(l.hold_max_pos_error_m);
      j["hold_max_wander_m"] = Round(l.hold_max_wander_m);
    }
    legs.push_back(j);
  }
  m["legs"] = legs;
  if (lost_fix_) {
    m["gps_lost_at_s"] = Round(lost_at_s_);
    m["gps_lost_at_m"] = Round(Horizontal(lost_at_));
    m["loc_rmse_m"] = loc_count_ ? Round(std::sqrt(loc_sq_sum_ / loc_count_)) : 0.0;
    m["loc_max_error_m"] = Round(loc_max_);
    m["loc_final_error_m"] = Round(loc_last_);
    m["loc_abs_rmse_m"] = loc_count_ ? Round(std::sqrt(loc_abs_sq_sum_ / loc_count_)) : 0.0;
    m["loc_abs_max_error_m"] = Round(loc_abs_max_);
  }
  if (jam_seen_) m["jam_detected_at_s"] = Round(jam_at_s_);
  if (holding_) {
    m["hold_duration_s"] = Round(hold_end_s_ - hold_start_s_);
    m["hold_drift_max_m"] = Round(hold_drift_max_);
    m["hold_drift_end_m"] = Round(hold_drift_end_);
    m["hold_dead_reckoning_error_m"] = Round(hold_est_error_end_);
  }
  return m;
}

}  // namespace boomerang::rig

#pragma once
// Metrics of one flight, accumulated from truth and the nav's outputs at the record
// rate. All positions here are in the home frame: the world frame shifted so the
// take-off point (body at rest on the ground) is the origin, as the nav sees it.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "rig/base/msgs/status.h"
#include "rig/base/msgs/time.h"

namespace boomerang::rig {

struct FlightSample {
  msgs::TimeNs t = 0;
  Eigen::Vector3d p_true = Eigen::Vector3d::Zero();  // home frame
  Eigen::Vector3d v_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_est = Eigen::Vector3d::Zero();      // home frame: for localisation errors
  Eigen::Vector3d p_est_nav = Eigen::Vector3d::Zero();  // relative to the nav's own home: for control errors
  Eigen::Vector3d destination = Eigen::Vector3d::Zero();
  msgs::NavState mode = msgs::NavState::kIdle;
  bool gps_fix = false;
  bool jammed = false;  // the nav has declared jamming
};

// One stretch of constant destination.
struct Leg {
  double start_s = 0.0, end_s = 0.0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double length_m = 0.0;         // horizontal
  double max_progress_m = 0.0;   // along the leg direction
  double last_outside_s = -1.0;  // last time the horizontal error was > tolerance
  bool settled_window = false;   // a hold window has begun
  double hold_start_s = 0.0;
  double hold_max_alt_error_m = 0.0;
  double hold_max_pos_error_m = 0.0;
  double final_error_m = 0.0;
  double min_error_m = 1e300;  // closest horizontal approach to the target
  // The same step response judged on the nav's own estimate: the controller's view,
  // without the GPS error the estimate carries.
  double nav_max_progress_m = 0.0;
  double nav_last_outside_s = -1.0;
  double nav_final_error_m = 0.0;
  // Station keeping: the largest horizontal distance from the mean position over the
  // hold window (what the controller holds, apart from the GPS's slowly varying error).
  double hold_max_wander_m = 0.0;
};

struct FlightMetricsParams {
  double settle_tolerance_m = 1.0;  // a step is settled within this horizontal distance
  // A hold window opens once the vehicle has arrived: within these of the target. The
  // errors over the window are then reported against whatever bound a test sets.
  double hold_alt_tolerance_m = 0.1;
  double hold_pos_tolerance_m = 1.0;
  double min_step_length_m = 5.0;  // shorter legs are holds, not steps
};

class FlightMetrics {
 public:
  explicit FlightMetrics(FlightMetricsParams params = {});
  void Observe(const FlightSample& s);
  // Ends the last leg and returns the metrics object for summary.json.
  nlohmann::json Summary();

  double loc_error_max_m() const { return loc_max_; }

 private:
  void CloseLeg();
  FlightMetricsParams params_;
  std::vector<Leg> legs_;
  bool in_leg_ = false;
  Leg leg_;
  std::vector<Eigen::Vector2d> hold_xy_;  // true positions in the current hold window
  double last_t_ = 0.0;
  double max_height_ = 0.0;
  // GPS loss and dead reckoning.
  bool had_fix_ = false, lost_fix_ = false;
  double lost_at_s_ = 0.0;
  Eigen::Vector3d lost_at_ = Eigen::Vector3d::Zero();
  double loc_sq_sum_ = 0.0, loc_max_ = 0.0, loc_last_ = 0.0;  // home frame
  double loc_abs_sq_sum_ = 0.0, loc_abs_max_ = 0.0;           // world frame
  std::int64_t loc_count_ = 0;
  // Jam hold.
  bool jam_seen_ = false;
  double jam_at_s_ = 0.0;
  bool holding_ = false;
  Eigen::Vector3d hold_point_ = Eigen::Vector3d::Zero();
  double hold_drift_max_ = 0.0, hold_drift_end_ = 0.0, hold_start_s_ = 0.0, hold_end_s_ = 0.0;
  double hold_est_error_end_ = 0.0;
  Eigen::Vector3d last_true_ = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::rig

#pragma once
// The picture of a Monte Carlo run (`boomerang trials`): DIR/report.png (1600 x 1200), four
// panels in a 2 x 2 grid, in reading order, drawn with OpenCV through rig::PlotAxes:
//   1. every true track over the map (the orthophoto under it when all trials flew the
//      same one), home and the jam points marked;
//   2. the landing points around home, with the success radius drawn;
//   3. the empirical CDF of home_error_m;
//   4. home_error_m against one sampled parameter (e.g. the wind speed).
// Pure drawing: the runner gathers the data (results.jsonl and the per-trial tracks).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/world_params.h"

namespace boomerang::tools::trials {

struct TrialsReportTrial {
  int index = 0;                                        // trial number
  std::string outcome;                                  // landed, crashed, timeout, aborted, error
  bool success = false;                                 // landed within the success radius
  double home_error_m = 0.0;                            // NaN when the trial has none (an error)
  Eigen::Vector2d landing_H = Eigen::Vector2d::Zero();  // end point relative to home, m (x east, y north)
  std::optional<Eigen::Vector2d> gps_lost_H;            // where GPS was lost, relative to home
  std::optional<double> parameter;                      // the sampled value of the chosen parameter
  std::vector<Eigen::Vector2d> track_W;                 // the true track, world frame, m (any sampling)
  Eigen::Vector2d home_W = Eigen::Vector2d::Zero();     // take-off point, world frame
};

struct TrialsReportInput {
  std::string title;  // e.g. "trials_autzen: 300 trials, seed 1"
  double success_radius_m = 5.0;
  std::string parameter_name;  // x axis of panel 4 (e.g. "wind_speed_mps"); empty: panel 4 shows error vs trial
  // The world every trial flew, when they all flew the same orthophoto: drawn under the
  // tracks. Unset (or a generated world): the tracks are drawn on white.
  std::optional<render::WorldParams> shared_world;
  std::vector<TrialsReportTrial> trials;
};

// Writes the report to `png_path` (creates nothing else). Throws std::runtime_error when
// the file cannot be written.
void WriteTrialsReport(const TrialsReportInput& input, const std::string& png_path);

}  // namespace boomerang::tools::trials

#pragma once
// trajectory.png: the flight seen from above over the nav's map (with where the GPS was
// lost and where it landed), height over time, and the localisation error over time.
#include <string>

#include "rig/trajectory_recorder.h"

namespace boomerang::rig {

struct PlotAnnotations {
  Eigen::Vector2d home_W = Eigen::Vector2d::Zero();  // take-off point, world
  std::vector<Eigen::Vector2d> map_points_W;         // the nav's ground map, world
  bool jammer = false;
  Eigen::Vector3d jammer_center_W = Eigen::Vector3d::Zero();
  double jammer_radius_m = 0.0;
  std::string title;
};

void WriteTrajectoryPlot(const std::string& path, const std::vector<TrajectoryRow>& rows, const PlotAnnotations& notes);

}  // namespace boomerang::rig

#pragma once
// trajectory.csv: one row per recorded step, truth beside the nav estimate. Rows are
// formatted with fixed precision so the same run gives the same bytes.
#include <cstdio>
#include <string>
#include <vector>

#include "physics/truth.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/status.h"

namespace boomerang::rig {

struct TrajectoryRow {
  double t = 0, x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, roll = 0, pitch = 0, yaw = 0;
  double est_x = 0, est_y = 0, est_z = 0, est_yaw = 0;
  bool gps_ok = false;
  msgs::NavState mode = msgs::NavState::kIdle;
  double dest_x = 0, dest_y = 0, dest_z = 0;
  double m0 = 0, m1 = 0, m2 = 0, m3 = 0;                             // motor rpm
  msgs::NavHealthState nav_status = msgs::NavHealthState::kHealthy;  // the nav's integrity monitor
};

TrajectoryRow MakeRow(const physics::Truth& truth, const msgs::NavEstimate& est, bool gps_ok, msgs::NavState mode,
                      const Eigen::Vector3d& destination_W);

// Roll, pitch, yaw (ZYX, rad) of a rotation, the order the CSV and the commands use.
Eigen::Vector3d RollPitchYaw(const Eigen::Quaterniond& q);

// Writes rows as trajectory.csv.
void WriteTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows);

class TrajectoryRecorder {
 public:
  // Rows are kept in memory (a 20-minute flight at 50 Hz is 60k rows) and written at the end.
  void Reserve(std::size_t rows) { rows_.reserve(rows); }
  void Add(const TrajectoryRow& row) { rows_.push_back(row); }
  const std::vector<TrajectoryRow>& rows() const { return rows_; }
  void WriteCsv(const std::string& path) const { WriteTrajectoryCsv(path, rows_); }

 private:
  std::vector<TrajectoryRow> rows_;
};

}  // namespace boomerang::rig

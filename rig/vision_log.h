#pragma once
// vision.csv: one row per camera frame the nav received, what the vision pipeline made
// of it, and (from the rig's side) the truth to judge it by.
#include <string>
#include <vector>

namespace boomerang::rig {

struct VisionLogRow {
  double t = 0.0;
  double height_true_m = 0.0;  // true height above the take-off ground
  bool gps_good = false;
  bool flying = false;
  int features = 0;
  bool localised = false, fix_accepted = false, fix_fused = false, odometry = false;
  int matches = 0, inliers = 0;
  double error_m = 0.0;                     // horizontal nav error in the home frame after the frame
  double mean_dn = 0.0, contrast_dn = 0.0;  // the frame's brightness and contrast, grey levels
  double fix_scale = 0.0;                   // the map alignment's scale (0: none)
  std::string reason;
};

void WriteVisionCsv(const std::string& path, const std::vector<VisionLogRow>& rows);

}  // namespace boomerang::rig

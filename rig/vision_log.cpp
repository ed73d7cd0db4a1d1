#include "rig/vision_log.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace boomerang::rig {

void WriteVisionCsv(const std::string& path, const std::vector<VisionLogRow>& rows) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f.get(),
               "t,height_true_m,gps_good,flying,features,localised,fix_accepted,fix_fused,matches,inliers,odometry,"
               "error_m,mean_dn,contrast_dn,fix_scale,reason\n");
  for (const VisionLogRow& r : rows) {
    std::fprintf(f.get(), "%.3f,%.3f,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.4f,%.2f,%.2f,%.4f,%s\n", r.t, r.height_true_m,
                 r.gps_good, r.flying, r.features, r.localised, r.fix_accepted, r.fix_fused, r.matches, r.inliers,
                 r.odometry, r.error_m, r.mean_dn, r.contrast_dn, r.fix_scale, r.reason.c_str());
  }
  if (std::ferror(f.get())) throw std::runtime_error(path + ": write failed");
}

}  // namespace boomerang::rig

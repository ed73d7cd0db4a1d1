#include "rig/trajectory_recorder.h"

#include <cmath>
#include <stdexcept>

namespace boomerang::rig {

Eigen::Vector3d RollPitchYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

TrajectoryRow MakeRow(const physics::Truth& truth, const msgs::NavEstimate& est, bool gps_ok, msgs::NavState mode,
                      const Eigen::Vector3d& destination_W) {
  TrajectoryRow r;
  r.t = msgs::ToSeconds(truth.t);
  r.x = truth.p_WB.x();
  r.y = truth.p_WB.y();
  r.z = truth.p_WB.z();
  r.vx = truth.v_WB.x();
  r.vy = truth.v_WB.y();
  r.vz = truth.v_WB.z();
  const Eigen::Vector3d rpy = RollPitchYaw(truth.q_WB);
  r.roll = rpy.x();
  r.pitch = rpy.y();
  r.yaw = rpy.z();
  r.est_x = est.p_WB.x();
  r.est_y = est.p_WB.y();
  r.est_z = est.p_WB.z();
  r.est_yaw = RollPitchYaw(est.q_WB).z();
  r.gps_ok = gps_ok;
  r.mode = mode;
  r.dest_x = destination_W.x();
  r.dest_y = destination_W.y();
  r.dest_z = destination_W.z();
  r.m0 = truth.motor_rpm[0];
  r.m1 = truth.motor_rpm[1];
  r.m2 = truth.motor_rpm[2];
  r.m3 = truth.motor_rpm[3];
  return r;
}

void WriteTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fputs(
      "t,x,y,z,vx,vy,vz,roll,pitch,yaw,est_x,est_y,est_z,est_yaw,gps_ok,mode,dest_x,dest_y,dest_z,"
      "rpm0,rpm1,rpm2,rpm3,nav_status\n",
      f);
  for (const auto& r : rows) {
    std::fprintf(f,
                 "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%d,%s,%.3f,%.3f,%.3f,"
                 "%.1f,%.1f,%.1f,%.1f,%s\n",
                 r.t, r.x, r.y, r.z, r.vx, r.vy, r.vz, r.roll, r.pitch, r.yaw, r.est_x, r.est_y, r.est_z, r.est_yaw,
                 r.gps_ok ? 1 : 0, msgs::ToString(r.mode), r.dest_x, r.dest_y, r.dest_z, r.m0, r.m1, r.m2, r.m3,
                 msgs::ToString(r.nav_status));
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace boomerang::rig

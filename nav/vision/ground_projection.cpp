#include "nav/vision/ground_projection.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace boomerang::nav {

GroundProjector::GroundProjector(const CameraIntrinsics& intrinsics, const GroundProjectorParams& params)
    : intrinsics_(intrinsics), params_(params) {
  if (!(intrinsics.fx() > 0.0 && intrinsics.fy() > 0.0)) {
    throw std::invalid_argument("GroundProjector: focal lengths must be > 0");
  }
  ValidateParams("projection", params);
  min_down_ = std::sin(params.min_depression_rad);
}

Eigen::Matrix3d GroundProjector::R_BC() {
  Eigen::Matrix3d r;
  // Columns: the camera axes in the body frame. x_C = -y_B, y_C = -x_B, z_C = -z_B.
  r.col(0) = -Eigen::Vector3d::UnitY();
  r.col(1) = -Eigen::Vector3d::UnitX();
  r.col(2) = -Eigen::Vector3d::UnitZ();
  return r;
}

void GroundProjector::PixelsToRays_C(const std::vector<cv::Point2f>& pixels,
                                     std::vector<Eigen::Vector3d>& rays_C) const {
  rays_C.resize(pixels.size());
  if (pixels.empty()) return;
  std::vector<cv::Point2d> in(pixels.begin(), pixels.end()), normalised;
  // Without distortion undistortPoints is exactly K^-1; with it, iterate to convergence
  // rather than OpenCV's default 5 steps.
  cv::undistortPoints(in, normalised, cv::Mat(CvCameraMatrix(intrinsics_)), cv::Mat(CvDistortion(intrinsics_)),
                      cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
  for (std::size_t i = 0; i < normalised.size(); ++i) {
    rays_C[i] = Eigen::Vector3d(normalised[i].x, normalised[i].y, 1.0);
  }
}

std::optional<Eigen::Vector3d> GroundProjector::IntersectGround(const Eigen::Vector3d& ray_C,
                                                                const Eigen::Matrix3d& R_WC,
                                                                const Eigen::Vector3d& p_WC, double height_m) const {
  if (!(height_m > 0.0)) return std::nullopt;
  const Eigen::Vector3d d_W = R_WC * ray_C;
  const double down = -d_W.z();
  // Within 1e-9 rad of the horizon counts as on it (rounding in the attitude would
  // otherwise put the point 1e17 m away).
  if (!(down > std::max(min_down_, 1e-9) * d_W.norm())) return std::nullopt;
  // p_WC + t d_W reaches z = p_WC.z - height at t = height / down.
  const double t = height_m / down;
  return Eigen::Vector3d(p_WC.x() + t * d_W.x(), p_WC.y() + t * d_W.y(), p_WC.z() - height_m);
}

std::optional<Eigen::Vector3d> GroundProjector::Project(const cv::Point2f& pixel, const Eigen::Quaterniond& q_WB,
                                                        const Eigen::Vector3d& p_WB, double height_m) const {
  std::vector<std::optional<Eigen::Vector3d>> ground;
  ProjectAll({pixel}, q_WB, p_WB, height_m, ground);
  return ground[0];
}

void GroundProjector::ProjectAll(const std::vector<cv::Point2f>& pixels, const Eigen::Quaterniond& q_WB,
                                 const Eigen::Vector3d& p_WB, double height_m,
                                 std::vector<std::optional<Eigen::Vector3d>>& ground) const {
  std::vector<Eigen::Vector3d> rays;
  PixelsToRays_C(pixels, rays);
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_WC = R_WB * R_BC();
  const Eigen::Vector3d p_WC = p_WB + R_WB * params_.p_BC;
  ground.resize(pixels.size());
  for (std::size_t i = 0; i < rays.size(); ++i) ground[i] = IntersectGround(rays[i], R_WC, p_WC, height_m);
}

}  // namespace boomerang::nav

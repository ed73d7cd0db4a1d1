#include "render/camera_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/input_error.h"

namespace boomerang::render {

CameraModel::CameraModel(const CameraParams& params) : params_(params) {
  ValidateParams("camera", params_);
  const CameraParams& p = params_;
  binning_ =
      std::min(static_cast<double>(p.sensor_width_px) / p.width, static_cast<double>(p.sensor_height_px) / p.height);
  if (p.fx > 0.0) {
    fx_ = p.fx;
    fy_ = p.fy > 0.0 ? p.fy : p.fx;
    cx_ = p.cx;
    cy_ = p.cy;
  } else {
    fx_ = fy_ = (p.focal_length_mm * 1e-3) / (p.pixel_size_um * 1e-6 * binning_);
    cx_ = 0.5 * (p.width - 1);
    cy_ = 0.5 * (p.height - 1);
  }
}

cv::Matx33d CameraModel::CameraMatrix() const { return {fx_, 0.0, cx_, 0.0, fy_, cy_, 0.0, 0.0, 1.0}; }

cv::Mat CameraModel::DistCoeffs() const {
  const BrownConrady& d = params_.distortion;
  return (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
}

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& x) const {
  const BrownConrady& d = params_.distortion;
  const double r2 = x.squaredNorm();
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  const double xy = x.x() * x.y();
  return {x.x() * radial + 2.0 * d.p1 * xy + d.p2 * (r2 + 2.0 * x.x() * x.x()),
          x.y() * radial + d.p1 * (r2 + 2.0 * x.y() * x.y()) + 2.0 * d.p2 * xy};
}

std::optional<Eigen::Vector2d> CameraModel::Undistort(const Eigen::Vector2d& x_distorted) const {
  const BrownConrady& d = params_.distortion;
  if (d.IsZero()) return x_distorted;
  Eigen::Vector2d x = x_distorted;
  for (int iter = 0; iter < 60; ++iter) {
    const double r2 = x.squaredNorm();
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const double dradial = d.k1 + r2 * (2.0 * d.k2 + 3.0 * r2 * d.k3);  // d radial / d r2
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2.0 * x.x() * x.x() * dradial + 2.0 * d.p1 * x.y() + 6.0 * d.p2 * x.x();
    j(0, 1) = 2.0 * x.x() * x.y() * dradial + 2.0 * d.p1 * x.x() + 2.0 * d.p2 * x.y();
    j(1, 0) = j(0, 1);
    j(1, 1) = radial + 2.0 * x.y() * x.y() * dradial + 6.0 * d.p1 * x.y() + 2.0 * d.p2 * x.x();
    const double det = j.determinant();
    // A non-positive Jacobian means the polynomial has folded over: no physical ray.
    if (!(det > 0.0)) return std::nullopt;
    const Eigen::Vector2d residual = Distort(x) - x_distorted;
    if (residual.norm() < 1e-15) return x;
    x -= j.inverse() * residual;
    if (!x.allFinite() || x.norm() > 1e3) return std::nullopt;
  }
  if ((Distort(x) - x_distorted).norm() < 1e-12) return x;
  return std::nullopt;
}

std::optional<Eigen::Vector2d> CameraModel::ProjectCamera(const Eigen::Vector3d& p_C, bool distort) const {
  if (!(p_C.z() > 0.0)) return std::nullopt;
  Eigen::Vector2d x(p_C.x() / p_C.z(), p_C.y() / p_C.z());
  if (distort) x = Distort(x);
  return Eigen::Vector2d(fx_ * x.x() + cx_, fy_ * x.y() + cy_);
}

std::optional<Eigen::Vector2d> CameraModel::Project(const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& p_W,
                                                    bool distort) const {
  return ProjectCamera(X_WC.inverse() * p_W, distort);
}

std::optional<Eigen::Vector2d> CameraModel::PixelToRay(const Eigen::Vector2d& pixel, bool distort) const {
  const Eigen::Vector2d xd((pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_);
  if (!distort) return xd;
  return Undistort(xd);
}

cv::Mat CameraModel::RayTable(bool distort) const {
  cv::Mat table(height(), width(), CV_32FC2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height(); ++v) {
    auto* row = table.ptr<cv::Vec2f>(v);
    for (int u = 0; u < width(); ++u) {
      const auto ray = PixelToRay(Eigen::Vector2d(u, v), distort);
      row[u] = ray ? cv::Vec2f(static_cast<float>(ray->x()), static_cast<float>(ray->y())) : cv::Vec2f(nan, nan);
    }
  }
  return table;
}

Eigen::Matrix3d CameraModel::R_BC() {
  Eigen::Matrix3d r;
  // Columns: the camera's x, y, z axes expressed in the body frame.
  r << 0.0, -1.0, 0.0,  //
      -1.0, 0.0, 0.0,   //
      0.0, 0.0, -1.0;
  return r;
}

Eigen::Isometry3d CameraModel::CameraPose(const Eigen::Isometry3d& X_WB) const {
  const Eigen::Matrix3d R_WB = X_WB.linear();
  Eigen::Matrix3d R_WB_mount = R_WB;
  if (params_.mount.gimbal_level) {
    const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
    R_WB_mount = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WB_mount * R_BC();
  X_WC.translation() = X_WB.translation() + R_WB * params_.mount.p_BC;
  return X_WC;
}

}  // namespace boomerang::render

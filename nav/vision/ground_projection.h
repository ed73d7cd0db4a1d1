#pragma once
// Pixel -> point on the ground in the world frame: the undistorted pinhole ray, rotated
// by the attitude estimate into the world, intersected with the ground plane `height`
// below the camera. For a level nadir camera this is the paper's
//   L = pixel offset * height / focal length,
// generalised to any attitude (and to lens distortion).
//
// Frames: world W is ENU, body B is FLU, camera C the optical frame (x right, y down,
// z along the view). Nadir mount (the renderer's convention): z_C = -z_B, y_C = -x_B,
// x_C = -y_B, so the top of the image points forward.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/ground_projection_params.h"

namespace boomerang::nav {

class GroundProjector {
 public:
  // `intrinsics`: of the frame the pixels come from (for an undistorted frame, the
  // undistorter's new camera matrix and zero distortion). Throws std::invalid_argument
  // for non-positive focal lengths or params out of range.
  explicit GroundProjector(const CameraIntrinsics& intrinsics, const GroundProjectorParams& params = {});

  // Rotation of the camera frame in the body frame for the nadir mount.
  static Eigen::Matrix3d R_BC();

  // Unit rays in the camera frame for (distorted) pixels.
  void PixelsToRays_C(const std::vector<cv::Point2f>& pixels, std::vector<Eigen::Vector3d>& rays_C) const;

  // Ground point (world, z = camera z - height_m) for one pixel; nullopt for a ray at or
  // above the horizon (or within min_depression_rad of it) and for height_m <= 0.
  // q_WB, p_WB: the body pose estimate; height_m: the camera's height above the ground
  // (barometer height above take-off + the camera's height above the take-off ground).
  std::optional<Eigen::Vector3d> Project(const cv::Point2f& pixel, const Eigen::Quaterniond& q_WB,
                                         const Eigen::Vector3d& p_WB, double height_m) const;

  // The same for many pixels (one undistortPoints call); `ground` gets one entry each.
  void ProjectAll(const std::vector<cv::Point2f>& pixels, const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB,
                  double height_m, std::vector<std::optional<Eigen::Vector3d>>& ground) const;

  // The intersection for a camera-frame ray; the core of the above.
  std::optional<Eigen::Vector3d> IntersectGround(const Eigen::Vector3d& ray_C, const Eigen::Matrix3d& R_WC,
                                                 const Eigen::Vector3d& p_WC, double height_m) const;

 private:
  CameraIntrinsics intrinsics_;
  GroundProjectorParams params_;
  double min_down_ = 0.0;  // sin(min_depression_rad): least -z of a unit world ray
};

}  // namespace boomerang::nav

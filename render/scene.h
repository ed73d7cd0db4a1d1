#pragma once
// What one frame shows, without any GL: the camera poses over the exposure and the
// sensor effects. The static part (intrinsics, ground world) is given to the Renderer
// once, as MuJoCo gives mjModel once and rebuilds mjvScene per frame; mjr draws it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "render/camera_model.h"
#include "rig/base/rng.h"

namespace boomerang::render {

struct Scene {
  // Camera poses in the world (ENU, ground plane z = 0): one for a sharp frame, several
  // for motion blur (the frame is their average). Never empty.
  std::vector<Eigen::Isometry3d> X_WC;
  // Apply the lens distortion (false: the ideal pinhole with the same intrinsics).
  bool distortion = true;
  // Exposure gain on the display-encoded values. > 0.
  double gain = 1.0;
  // Contrast about mid-grey after the gain: clamp((v - 0.5) * contrast + 0.5, 0, 1). > 0.
  double contrast = 1.0;
  // Sensor noise, 1-sigma in grey levels, per channel. >= 0.
  double noise_sigma = 0.0;
  // Seed of this frame's noise pattern (a pure function of it and the pixel).
  std::uint64_t noise_seed = 0;
};

// The body's state at the frame's t_sample (the middle of the exposure).
struct BodyState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();    // m/s, world frame
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();  // rad/s, body frame
};

// The scene the camera sees from `body`: the mount (and gimbal), motion blur from the
// body's motion during exposure_time_s, gain, contrast and noise from the camera's params.
// Draws exactly one number from `noise_rng` per frame (even without noise, so the stream
// does not shift when noise is switched on).
Scene MakeScene(const CameraModel& camera, const BodyState& body, Rng& noise_rng);

// A body pose from x, y, z (m) and roll, pitch, yaw (rad, Z-Y-X: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d PoseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

}  // namespace boomerang::render

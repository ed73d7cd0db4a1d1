#include "render/scene.h"

namespace boomerang::render {

Eigen::Isometry3d PoseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Scene MakeScene(const CameraModel& camera, const BodyState& body, Rng& noise_rng) {
  const CameraParams& p = camera.params();
  Scene scene;
  scene.gain = p.exposure_gain;
  scene.contrast = p.contrast;
  scene.noise_sigma = p.noise_sigma;
  scene.noise_seed = noise_rng.NextU64();
  if (p.exposure_time_s <= 0.0) {
    scene.X_WC.push_back(camera.CameraPose(body.X_WB));
    return scene;
  }
  // Sub-frames at the centres of blur_samples equal slices of the exposure, on the
  // constant twist at t_sample: p(t) = p + v t, R(t) = R exp(w_B t).
  const int n = p.blur_samples;
  scene.X_WC.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = p.exposure_time_s * ((i + 0.5) / n - 0.5);
    Eigen::Isometry3d X_WB = body.X_WB;
    X_WB.translation() += body.v_WB * t;
    const Eigen::Vector3d angle = body.w_WB_B * t;
    if (angle.norm() > 0.0) {
      X_WB.linear() = body.X_WB.linear() * Eigen::AngleAxisd(angle.norm(), angle.normalized()).toRotationMatrix();
    }
    scene.X_WC.push_back(camera.CameraPose(X_WB));
  }
  return scene;
}

}  // namespace boomerang::render

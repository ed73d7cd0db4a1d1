#include "nav/vision/vision_frontend.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <cmath>
#include <stdexcept>

namespace boomerang::nav {

namespace {
CameraIntrinsics Pinhole(const CameraIntrinsics& calibrated, const cv::Matx33d& new_camera_matrix) {
  CameraIntrinsics out;
  SetImageSize(out, CvImageSize(calibrated));
  SetCameraMatrix(out, new_camera_matrix);
  return out;
}

const VisionFrontendParams& Checked(const VisionFrontendParams& p) {
  ValidateParams("frontend", p);
  return p;
}
}  // namespace

VisionFrontend::VisionFrontend(const CameraIntrinsics& intrinsics, const VisionFrontendParams& params)
    : params_(Checked(params)),
      undistorted_(Pinhole(intrinsics, UndistortedCameraMatrix(intrinsics, params.undistort))),
      projector_(undistorted_, params.projection),
      detector_(params.detector) {
  // Only what the mode uses: the remap maps (2 MB at 640x480) or the detection mask.
  if (params_.undistort_mode == UndistortMode::kFrame) {
    undistorter_.emplace(intrinsics, params.undistort);
  } else {
    keypoint_undistorter_.emplace(intrinsics, CvCameraMatrix(undistorted_), FeatureDetector::kBorderPx);
  }
  if (params_.clahe_clip_limit > 0.0) {
    clahe_ = cv::createCLAHE(params_.clahe_clip_limit, cv::Size(params_.clahe_tiles, params_.clahe_tiles));
  }
}

const cv::Mat& VisionFrontend::Prepare(const msgs::Image& frame) {
  const cv::Mat& in = frame.pixels;
  if (in.type() == CV_8UC3) {
    cv::cvtColor(in, grey_.pixels, cv::COLOR_BGR2GRAY);
  } else if (in.type() == CV_8UC1) {
    in.copyTo(grey_.pixels);
  } else {
    throw std::invalid_argument("vision frontend: frames must be 8-bit grey or BGR");
  }
  if (clahe_) clahe_->apply(grey_.pixels, grey_.pixels);
  grey_.t_sample = frame.t_sample;
  if (!undistorter_) return grey_.pixels;  // keypoint mode
  undistorter_->Undistort(grey_, undistorted_frame_);
  return undistorted_frame_.pixels;
}

const Features& VisionFrontend::Detect() {
  DetectKeypoints();
  UndistortKeypoints();
  return features_;
}

const Features& VisionFrontend::DetectKeypoints() {
  if (keypoint_undistorter_) {
    features_ = detector_.Detect(grey_.pixels, keypoint_undistorter_->mask());
  } else {
    features_ = detector_.Detect(undistorted_frame_.pixels);
  }
  return features_;
}

void VisionFrontend::UndistortKeypoints() {
  raw_pixels_.clear();
  for (const cv::KeyPoint& k : features_.keypoints) raw_pixels_.push_back(k.pt);
  if (keypoint_undistorter_) {
    keypoint_undistorter_->Undistort(raw_pixels_, pixels_);
  } else {
    pixels_ = raw_pixels_;  // detected on an undistorted frame already
  }
  // The rays depend on the pixels only: computed once, projected with as many poses as
  // the pipeline needs (before and after a fix).
  projector_.PixelsToRays_C(pixels_, rays_C_);
}

bool VisionFrontend::Project(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB, double height_m,
                             std::vector<GroundFeature>& out) const {
  out.clear();
  // The camera's own height: the body's plus the mount offset turned into the world.
  const double camera_height = height_m + (q_WB * params_.projection.p_BC).z();
  if (!(camera_height >= params_.min_height_m)) return false;
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  Eigen::Matrix3d R_WM = R_WB;  // the camera mount's frame
  if (params_.gimbal_level) {
    const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
    R_WM = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const Eigen::Matrix3d R_WC = R_WM * GroundProjector::R_BC();
  const Eigen::Vector3d p_WC = p_WB + R_WB * params_.projection.p_BC;
  out.reserve(rays_C_.size());
  for (std::size_t i = 0; i < rays_C_.size(); ++i) {
    const std::optional<Eigen::Vector3d> ground = projector_.IntersectGround(rays_C_[i], R_WC, p_WC, camera_height);
    if (!ground) continue;
    GroundFeature f;
    f.p_W = ground->head<2>();
    const std::uint8_t* d = features_.descriptors.ptr<std::uint8_t>(static_cast<int>(i));
    std::copy(d, d + f.descriptor.size(), f.descriptor.begin());
    f.strength = features_.keypoints[i].response;
    f.pixel = pixels_[i];
    out.push_back(f);
  }
  return true;
}

bool VisionFrontend::Process(const msgs::Image& frame, const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB,
                             double height_m, std::vector<GroundFeature>& out) {
  Prepare(frame);
  Detect();
  return Project(q_WB, p_WB, height_m, out);
}

}  // namespace boomerang::nav

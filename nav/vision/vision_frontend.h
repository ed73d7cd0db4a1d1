#pragma once
// The front of the vision pipeline, one frame at a time: grey, contrast equalised
// (CLAHE: aerial texture is often flat, and FAST's fixed threshold would find nothing
// on a bare parking lot), features detected, their positions undistorted (or, as an
// option, the whole frame undistorted first), keypoints projected onto the ground with a
// pose estimate. The stages are public so `boomerang bench nav` can time
// each one; Process() runs them all. Buffers are reused from frame to frame.
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/feature_detector.h"
#include "nav/vision/ground_feature.h"
#include "nav/vision/ground_projection.h"
#include "nav/vision/keypoint_undistorter.h"
#include "nav/vision/undistorter.h"
#include "nav/vision/vision_frontend_params.h"
#include "rig/base/msgs/image.h"

namespace boomerang::nav {

class VisionFrontend {
 public:
  // `intrinsics`: the nav's camera model (its calibration, not the renderer's truth).
  // Throws std::invalid_argument for params out of range.
  VisionFrontend(const CameraIntrinsics& intrinsics, const VisionFrontendParams& params = {});

  // Grey, equalised and, in UndistortMode::kFrame, undistorted: the frame features are
  // detected on. The result stays valid until the next call.
  // std::invalid_argument for a frame of the wrong size or type.
  const cv::Mat& Prepare(const msgs::Image& frame);
  // Detects on the last prepared frame: DetectKeypoints() then UndistortKeypoints().
  const Features& Detect();
  // The two halves of Detect(), public so `boomerang bench nav` can time each: the
  // detector alone, then the kept points' undistorted positions and camera rays.
  const Features& DetectKeypoints();
  void UndistortKeypoints();
  // Projects the last detected keypoints with the body pose estimate; `height_m` is the
  // body origin's height above the ground. Keypoints whose ray misses the ground are
  // left out. Returns false (and an empty `out`) below min_height_m.
  bool Project(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB, double height_m,
               std::vector<GroundFeature>& out) const;
  // The three stages.
  bool Process(const msgs::Image& frame, const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB, double height_m,
               std::vector<GroundFeature>& out);

  const Features& features() const { return features_; }
  const FeatureDetector& detector() const { return detector_; }
  const VisionFrontendParams& params() const { return params_; }
  // The pinhole model of the undistorted positions (GroundFeature::pixel; no distortion).
  const CameraIntrinsics& undistorted_intrinsics() const { return undistorted_; }

 private:
  VisionFrontendParams params_;
  CameraIntrinsics undistorted_;
  GroundProjector projector_;
  FeatureDetector detector_;
  cv::Ptr<cv::CLAHE> clahe_;
  msgs::Image grey_;
  std::optional<Undistorter> undistorter_;                   // UndistortMode::kFrame only
  std::optional<KeypointUndistorter> keypoint_undistorter_;  // UndistortMode::kKeypoints only
  msgs::Image undistorted_frame_;
  Features features_;
  std::vector<cv::Point2f> raw_pixels_;
  std::vector<cv::Point2f> pixels_;      // undistorted
  std::vector<Eigen::Vector3d> rays_C_;  // of the detected keypoints, camera frame
};

}  // namespace boomerang::nav

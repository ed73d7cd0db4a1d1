#pragma once
// Keypoints and descriptors of one frame. Any OpenCV features2d detector by name (ORB,
// the paper's choice, by default); thinning so that points close to each other keep only
// the strongest (the paper's fix for its exploding processing time); a bounded count per
// frame spread evenly over the image by a grid. Descriptors are always 32-byte ORB, so
// the map and the matcher see one descriptor type whatever the detector.
//
// Deterministic for a given image and params once the caller fixes OpenCV's threading
// (cv::setNumThreads; the rig does it once at start-up, not this class).
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

#include "nav/vision/feature_detector_params.h"

namespace boomerang::nav {

struct Features {
  std::vector<cv::KeyPoint> keypoints;  // pixel coordinates of the input image
  cv::Mat descriptors;                  // CV_8UC1, one 32-byte ORB row per keypoint
};

class FeatureDetector {
 public:
  // ORB descriptors need this margin around a keypoint (ORB's edgeThreshold), px.
  static constexpr int kBorderPx = 31;

  // Throws std::invalid_argument for an unknown name (the message lists the valid ones)
  // or params out of range.
  explicit FeatureDetector(const FeatureDetectorParams& params = {});

  // `image`: CV_8UC1 grey or CV_8UC3 BGR (std::invalid_argument otherwise). Keypoints
  // come strongest first. `mask` (optional, CV_8UC1 of the image's size): detections only
  // where it is non-zero (for ORB applied to its candidates, after its budget).
  Features Detect(const cv::Mat& image, const cv::Mat& mask = cv::Mat());

  static const std::vector<std::string>& DetectorNames();
  const FeatureDetectorParams& params() const { return params_; }
  // The FAST threshold the next frame is detected with (ORB).
  int fast_threshold() const { return fast_threshold_; }

 private:
  // Strongest first, at most per-cell and max_features, none closer than min_distance_px.
  std::vector<cv::KeyPoint> Select(std::vector<cv::KeyPoint> candidates, cv::Size size) const;

  FeatureDetectorParams params_;
  cv::Ptr<cv::Feature2D> detector_;
  cv::Ptr<cv::ORB> orb_;  // descriptors (and detection when name is ORB)
  cv::Mat grey_;          // reused conversion buffer
  int fast_threshold_ = 20;
  int max_candidates_ = 0;
};

}  // namespace boomerang::nav

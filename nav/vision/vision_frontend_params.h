#pragma once
// The vision front end: contrast, detector, undistortion and ground projection
// (nav/vision/vision_frontend.h).
#include "nav/vision/feature_detector_params.h"
#include "nav/vision/ground_projection_params.h"
#include "nav/vision/undistorter_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

// What is undistorted: the detected keypoints' positions (ORB-SLAM's way: one small
// calculation per kept point) or every frame before detection (a full-frame remap, 13 %
// of the front end's instructions at 640x480; the descriptors then see straight lines
// straight).
enum class UndistortMode { kKeypoints, kFrame };
inline const EnumNames<UndistortMode> kUndistortModeNames = {{"keypoints", UndistortMode::kKeypoints},
                                                             {"frame", UndistortMode::kFrame}};

struct VisionFrontendParams {
  // ORB with an adaptive FAST threshold: over busy ground it rises (ORB's cost grows
  // with the corners it scores); at 10-40 m, where the orthophoto is magnified and soft,
  // it falls to find corners at all.
  FeatureDetectorParams detector{.max_features = 400, .adapt_fast_threshold = true};
  UndistorterParams undistort;
  UndistortMode undistort_mode = UndistortMode::kKeypoints;
  GroundProjectorParams projection;
  // CLAHE clip limit; 0 turns contrast equalisation off.
  double clahe_clip_limit = 2.0;
  // CLAHE tiles across the frame (each way).
  int clahe_tiles = 8;
  // A two-axis gimbal holds the camera level: only the body's yaw turns it.
  bool gimbal_level = false;
  // Below this camera height above the ground nothing is projected, m.
  double min_height_m = 2.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Inline(detector);
    a->Enum("undistort", undistort_mode, kUndistortModeNames);
    a->Inline(undistort, "undistort_");
    a->Inline(projection);
    a->Visit("clahe_clip_limit", clahe_clip_limit, "", Range::Between(0, 40));
    a->Visit("clahe_tiles", clahe_tiles, "", Range::Between(1, 64));
    a->Derived("gimbal_level", gimbal_level, "", Range::Any(), "camera.mount.gimbal_level");
    a->Visit("min_height_m", min_height_m, "m", Range::Above(0, 10000));
  }
};

}  // namespace boomerang::nav

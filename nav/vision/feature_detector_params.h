#pragma once
// Which detector, how many points and how spread (nav/vision/feature_detector.h).
#include <string>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::nav {

// The detectors FeatureDetector builds (nav/vision/feature_detector.cpp).
inline const std::vector<std::string> kDetectorNames = {"ORB",   "FAST",  "GFTT", "SIFT", "MSER",  "AGAST",
                                                        "BRISK", "AKAZE", "KAZE", "STAR", "HARRIS"};

struct FeatureDetectorParams {
  // Detector: one of kDetectorNames (ORB, FAST, GFTT, SIFT, MSER,
  // AGAST, BRISK, AKAZE, KAZE from OpenCV; STAR, this project's CenSurE; HARRIS, GFTT
  // with the Harris measure).
  std::string name = "ORB";
  // Most keypoints kept per frame.
  int max_features = 500;
  // Kept keypoints are at least this far apart, px; of closer ones the strongest stays.
  // 0 disables thinning.
  double min_distance_px = 8.0;
  // Even spread: the image is cut into grid_cols x grid_rows cells and each keeps at most
  // max(1, max_features / (grid_cols * grid_rows)) points, strongest first.
  int grid_cols = 8;
  int grid_rows = 6;
  // ORB's FAST corner threshold, grey levels (OpenCV's default 20). Soft imagery (a
  // texture magnified at low altitude) needs less. ORB only.
  int fast_threshold = 20;
  // ORB only: after each frame, move the threshold by 2 towards between 1.5x and 4x
  // max_features candidates, within [min, max]: fewer corners are scored over busy
  // ground (the cost of ORB grows with them), more are found where it is soft. The
  // threshold of a frame depends on the frames before it, so keep one detector per
  // camera stream.
  bool adapt_fast_threshold = false;
  int min_fast_threshold = 5;
  int max_fast_threshold = 40;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Choice("detector", name, kDetectorNames);
    a->Visit("max_features", max_features, "", Range::Between(1, 100000));
    a->Visit("min_distance_px", min_distance_px, "px", Range::Between(0, 1000));
    a->Visit("grid_cols", grid_cols, "", Range::Between(1, 64));
    a->Visit("grid_rows", grid_rows, "", Range::Between(1, 64));
    a->Visit("fast_threshold", fast_threshold, "grey levels", Range::Between(1, 255));
    a->Visit("adapt_fast_threshold", adapt_fast_threshold);
    a->Visit("min_fast_threshold", min_fast_threshold, "grey levels", Range::Between(1, 255));
    a->Visit("max_fast_threshold", max_fast_threshold, "grey levels", Range::Between(1, 255));
    a->Check(min_fast_threshold <= max_fast_threshold, "min_fast_threshold", "must not exceed max_fast_threshold");
  }
};

}  // namespace boomerang::nav

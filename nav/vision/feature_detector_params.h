#pragma once
// Which detector, how many points and how spread (nav/vision/feature_detector.h).
#include <string>

namespace boomerang::nav {

struct FeatureDetectorParams {
  // Detector: one of FeatureDetector::DetectorNames() (ORB, FAST, GFTT, SIFT, MSER,
  // AGAST, BRISK, AKAZE, KAZE from OpenCV; STAR, this project's CenSurE; HARRIS, GFTT
  // with the Harris measure).
  std::string name = "ORB";
  // Most keypoints kept per frame. [1, 100000].
  int max_features = 500;
  // Kept keypoints are at least this far apart, px; of closer ones the strongest stays.
  // [0, 1000]; 0 disables thinning.
  double min_distance_px = 8.0;
  // Even spread: the image is cut into grid_cols x grid_rows cells and each keeps at most
  // max(1, max_features / (grid_cols * grid_rows)) points, strongest first. [1, 64] each.
  int grid_cols = 8;
  int grid_rows = 6;
  // ORB's FAST corner threshold, grey levels (OpenCV's default 20). Soft imagery (a
  // texture magnified at low altitude) needs less. [1, 255]; ORB only.
  int fast_threshold = 20;
  // ORB only: after each frame, move the threshold by 2 towards between 1.5x and 4x
  // max_features candidates, within [min, max]: fewer corners are scored over busy
  // ground (the cost of ORB grows with them), more are found where it is soft. The
  // threshold of a frame depends on the frames before it, so keep one detector per
  // camera stream. [1, 255], min <= max.
  bool adapt_fast_threshold = false;
  int min_fast_threshold = 5;
  int max_fast_threshold = 40;
};

}  // namespace boomerang::nav

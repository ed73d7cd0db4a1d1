#pragma once
// The paper's "percent of tracked features" and "average feature point drift", made
// exact with the ground truth. A keypoint p of the first image is *eligible* when its
// predicted position H p falls inside the second image with its whole region (radius
// size / 2, scaled by H) — a detector cannot find again what the second frame cuts off.
// It is *found* (tracked) when the second image has a keypoint within epsilon_px of H p;
// each keypoint of the second image is claimed at most once, closest pairs first, so
// "found" is a one-to-one assignment and a dense detector cannot count one point twice.
// Drift is the distance between a found point and its prediction.
//
// A dense detector finds "something" within epsilon of almost any position: FAST's ten
// thousand points per 512 x 512 frame put one within 3 px of a random spot about two
// times in three. So each result also carries the rate chance alone would give, from the
// second image's keypoint density: 1 - exp(-density * pi * epsilon^2).
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <utility>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::tools::detector_bench {

struct TrackingParams {
  // Largest distance between a keypoint of the second image and the predicted position
  // for the feature to count as found, px. 3 px, as SuperPoint's repeatability.
  double epsilon_px = 3.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("epsilon_px", epsilon_px, "px", Range::Above(0, 50));
  }
};

struct TrackingResult {
  int eligible = 0;  // first-image keypoints predicted inside the second image
  int found = 0;     // of those, found again within epsilon
  double drift_sum_px = 0.0;
  double chance_pct = 0.0;                   // percent found by chance alone at the second image's density
  std::vector<std::pair<int, int>> matches;  // (index in a, index in b), ascending in a
  double TrackedPercent() const { return eligible > 0 ? 100.0 * found / eligible : 0.0; }
  // Mean drift of the found ones, px; NaN when none was found.
  double MeanDriftPx() const;
};

// `H_ab`: pixels of a -> pixels of b. `size_b`: the second image's size.
TrackingResult TrackFeatures(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                             const cv::Matx33d& H_ab, cv::Size size_b, const TrackingParams& params = {});

// Whether a region of radius `radius_px` around p, mapped by H, lies inside `size`
// (pixel centres 0 .. size - 1); `mapped` gets H p.
bool RegionInside(const cv::Matx33d& H, const cv::Point2d& p, double radius_px, cv::Size size, cv::Point2d& mapped);

}  // namespace boomerang::tools::detector_bench

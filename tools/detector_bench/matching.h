#pragma once
// The descriptor half of the standard protocol:
//  - matching score (Mikolajczyk et al. 2005): the descriptors are matched one to one
//    (mutual nearest neighbours, over all keypoints with a descriptor: the same matches
//    the homography uses, computed once); the matches between two regions of the common
//    part count, and one is correct when its two regions overlap with error <= 40 %
//    (overlap.h). Score = correct matches / min(common_a, common_b) of the described
//    keypoints.
//  - homography accuracy (HPatches images, as in SuperPoint, DeTone et al. 2018): H is
//    estimated from the mutual-nearest-neighbour matches of all keypoints with RANSAC
//    (OpenCV's findHomography, 3 px, its random generator seeded before every call); the
//    error is the mean distance of the first image's four corners mapped by the estimate
//    and by the truth; the pair counts as correct at e px when the error is <= e.
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

#include "rig/base/params.h"
#include "tools/detector_bench/overlap.h"

namespace boomerang::tools::detector_bench {

// Mutual nearest neighbours (what cv::BFMatcher with cross-check gives), queryIdx in a,
// trainIdx in b, ascending in queryIdx; on equal distances the lower index wins. Brute
// force, written here: OpenCV's Hamming matcher pays a call per pair, ten times slower.
// `norm`: cv::NORM_HAMMING (CV_8UC1 rows) or cv::NORM_L2 (any depth, compared as float;
// DMatch::distance is the squared distance).
std::vector<cv::DMatch> MutualNearestMatches(const cv::Mat& descriptors_a, const cv::Mat& descriptors_b, int norm);

struct MatchingScoreResult {
  int common_a = 0;
  int common_b = 0;
  int matches = 0;  // one-to-one descriptor matches among the common regions
  int correct = 0;  // of those, overlap error <= max_overlap_error
  double ScorePercent() const;
};

// `part`: the common part of the described keypoints; `matches`: MutualNearestMatches of
// their descriptors.
MatchingScoreResult MatchingScore(const CommonPart& part, const std::vector<cv::DMatch>& matches,
                                  const RepeatabilityParams& params = {});

struct HomographyParams {
  // RANSAC reprojection threshold, px.
  double ransac_threshold_px = 3.0;
  // RANSAC iterations at most.
  int ransac_iterations = 2000;
  // Seed of cv::theRNG() before each findHomography (determinism).
  std::uint64_t ransac_seed = 0x5eed;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("ransac_threshold_px", ransac_threshold_px, "px", Range::Above(0, 50));
    a->Visit("ransac_iterations", ransac_iterations, "", Range::Between(1, 100000));
    a->Visit("ransac_seed", ransac_seed);
  }
};

struct HomographyResult {
  int matches = 0;
  int inliers = 0;
  bool estimated = false;
  double corner_error_px = 0.0;  // infinity when not estimated
  bool CorrectAt(double px) const { return estimated && corner_error_px <= px; }
};

HomographyResult EstimateHomography(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                                    const std::vector<cv::DMatch>& matches, const cv::Matx33d& H_true, cv::Size size_a,
                                    const HomographyParams& params = {});

}  // namespace boomerang::tools::detector_bench

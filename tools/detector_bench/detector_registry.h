#pragma once
// The detectors of the benchmark, by name: the seven of the paper's Table 4 (FAST, GFTT,
// SIFT, SURF, MSER, STAR, ORB) and five more (AGAST, BRISK, AKAZE, KAZE, HARRIS), each
// with OpenCV's default parameters. STAR is nav::StarDetector (CenSurE); SURF comes from
// OpenCV's xfeatures2d when the installed OpenCV has it (found at configure time) and is
// otherwise kept in the list as unavailable, with the reason, never dropped.
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

namespace boomerang::tools::detector_bench {

struct BenchDetector {
  std::string name;
  // Null when the detector is unavailable in this build; `unavailable` then says why.
  cv::Ptr<cv::Feature2D> detector;
  std::string unavailable;
  // Whether it has a descriptor of its own; the others borrow ORB's (see Describe).
  bool own_descriptor = false;
  // Distance of its descriptors (cv::NORM_HAMMING or cv::NORM_L2).
  int norm = cv::NORM_HAMMING;
  bool available() const { return !detector.empty(); }
  // "own" or "ORB (borrowed)", for the tables.
  std::string DescriptorName() const;
};

// In table order: the paper's seven first, as in its Table 4, then the added five.
const std::vector<std::string>& DetectorNames();
// Whether `name` is one of the paper's Table 4 detectors.
bool InPaperTable(const std::string& name);
// Throws std::invalid_argument for a name not in DetectorNames() (the message lists them).
BenchDetector MakeDetector(const std::string& name);
// "FAST,ORB" -> {"FAST", "ORB"}; "all" or "" -> DetectorNames(). Names are upper-cased;
// an unknown one is BadInput (the option --detectors). Duplicates are kept once, first place.
std::vector<std::string> ParseDetectorList(const std::string& list);

// Descriptors of `keypoints` (replaced by those that got one) on a CV_8UC1 image. A
// detector with its own descriptor computes it; the others get ORB's 32-byte descriptor
// on a 31 px patch at level 0, oriented by ORB's intensity centroid, as the nav stack's
// nav::FeatureDetector does: points closer than 31 px to the border get none.
void Describe(const BenchDetector& detector, const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints,
              cv::Mat& descriptors);

}  // namespace boomerang::tools::detector_bench

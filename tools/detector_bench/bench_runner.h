#pragma once
// Runs every detector over every image of a PairSet and measures each pair.
//
// Detection: each detector once on the first image, untimed (set-up costs); then for each
// image in turn, every detector detects on it (so a slow spell of the machine hits all
// detectors alike); each detect() call is timed alone (wall clock and the thread's CPU
// time), with OpenCV on one thread (the caller sets cv::setNumThreads(1)). Descriptors
// are computed afterwards, untimed.
// Per pair: tracking (tracking.h), repeatability (overlap.h), matching score and
// homography accuracy (matching.h). Everything but the times is deterministic.
#include <iosfwd>
#include <string>
#include <vector>

#include "tools/detector_bench/detector_registry.h"
#include "tools/detector_bench/matching.h"
#include "tools/detector_bench/overlap.h"
#include "tools/detector_bench/pair_set.h"
#include "tools/detector_bench/tracking.h"

namespace boomerang::tools::detector_bench {

struct BenchParams {
  TrackingParams tracking;
  RepeatabilityParams repeatability;
  HomographyParams homography;
  // Timed detect() calls per image and detector; the median of a detector's calls over
  // a group of images is its time.
  int time_repeats = 1;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("tracking", tracking);
    a->Section("repeatability", repeatability);
    a->Section("homography", homography);
    a->Visit("time_repeats", time_repeats, "", Range::Between(1, 20));
  }
};

struct ImageDetection {
  int keypoints = 0;
  std::vector<double> wall_ms;  // one per repeat
  std::vector<double> cpu_ms;
};

struct PairMetrics {
  int pair = 0;  // index in PairSet::pairs
  int keypoints_a = 0;
  int keypoints_b = 0;
  TrackingResult tracking;  // matches cleared (not kept)
  int common_a = 0;
  int common_b = 0;
  int correspondences = 0;
  double repeatability_pct = 0.0;
  MatchingScoreResult matching;
  HomographyResult homography;
};

struct DetectorResults {
  std::string name;
  bool available = false;
  std::string unavailable;             // why not, when !available
  std::string descriptor;              // "own" or "ORB (borrowed)"
  std::vector<ImageDetection> images;  // per PairSet image (empty when unavailable)
  std::vector<PairMetrics> pairs;      // per PairSet pair (empty when unavailable)
};

// `progress`: one line per detector and stage, or null.
std::vector<DetectorResults> RunBench(const PairSet& set, const std::vector<std::string>& detector_names,
                                      const BenchParams& params, std::ostream* progress);

}  // namespace boomerang::tools::detector_bench

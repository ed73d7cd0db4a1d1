#include "tools/detector_bench/bench_runner.h"

#include <chrono>
#include <ctime>
#include <ostream>
#include <stdexcept>

namespace boomerang::tools::detector_bench {
namespace {

using Clock = std::chrono::steady_clock;

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

std::vector<DetectorResults> RunBench(const PairSet& set, const std::vector<std::string>& detector_names,
                                      const BenchParams& params, std::ostream* progress) {
  ValidateParams("bench", params);
  std::vector<BenchDetector> detectors;
  std::vector<DetectorResults> results;
  for (const std::string& name : detector_names) {
    detectors.push_back(MakeDetector(name));
    DetectorResults r;
    r.name = name;
    r.available = detectors.back().available();
    r.unavailable = detectors.back().unavailable;
    r.descriptor = detectors.back().DescriptorName();
    if (r.available) r.images.resize(set.images.size());
    results.push_back(std::move(r));
  }
  const std::size_t nd = detectors.size();
  std::vector<std::vector<std::vector<cv::KeyPoint>>> keypoints(nd);
  for (std::size_t d = 0; d < nd; ++d) keypoints[d].resize(set.images.size());

  // One untimed detection each first, so no detector's first call pays for its set-up.
  if (!set.images.empty()) {
    for (std::size_t d = 0; d < nd; ++d) {
      std::vector<cv::KeyPoint> k;
      if (detectors[d].available()) detectors[d].detector->detect(set.images[0].grey, k);
    }
  }
  // Detection, interleaved: image by image, every detector on it.
  for (std::size_t i = 0; i < set.images.size(); ++i) {
    const cv::Mat& grey = set.images[i].grey;
    for (std::size_t d = 0; d < nd; ++d) {
      if (!detectors[d].available()) continue;
      ImageDetection& det = results[d].images[i];
      for (int rep = 0; rep < params.time_repeats; ++rep) {
        std::vector<cv::KeyPoint> k;
        const double cpu0 = ThreadCpuMs();
        const auto t0 = Clock::now();
        detectors[d].detector->detect(grey, k);
        det.wall_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        det.cpu_ms.push_back(ThreadCpuMs() - cpu0);
        keypoints[d][i] = std::move(k);
      }
      det.keypoints = static_cast<int>(keypoints[d][i].size());
    }
    if (progress && ((i + 1) % 10 == 0 || i + 1 == set.images.size())) {
      *progress << "  detected " << (i + 1) << "/" << set.images.size() << " images" << std::endl;
    }
  }

  // Metrics, detector by detector (its descriptors live only meanwhile).
  for (std::size_t d = 0; d < nd; ++d) {
    if (!detectors[d].available()) continue;
    const auto t_describe = Clock::now();
    std::vector<std::vector<cv::KeyPoint>> described(set.images.size());
    std::vector<cv::Mat> descriptors(set.images.size());
    for (std::size_t i = 0; i < set.images.size(); ++i) {
      described[i] = keypoints[d][i];
      Describe(detectors[d], set.images[i].grey, described[i], descriptors[i]);
    }
    double s_geometry = 0.0, s_match = 0.0;
    const double s_describe = std::chrono::duration<double>(Clock::now() - t_describe).count();
    for (std::size_t p = 0; p < set.pairs.size(); ++p) {
      const ImagePair& pair = set.pairs[p];
      const auto t0 = Clock::now();
      const std::size_t a = static_cast<std::size_t>(pair.a), b = static_cast<std::size_t>(pair.b);
      const cv::Size size_a = set.images[a].grey.size(), size_b = set.images[b].grey.size();
      PairMetrics m;
      m.pair = static_cast<int>(p);
      m.keypoints_a = static_cast<int>(keypoints[d][a].size());
      m.keypoints_b = static_cast<int>(keypoints[d][b].size());
      m.tracking = TrackFeatures(keypoints[d][a], keypoints[d][b], pair.H, size_b, params.tracking);
      m.tracking.matches.clear();
      const RepeatabilityResult rep =
          Repeatability(keypoints[d][a], keypoints[d][b], pair.H, size_a, size_b, params.repeatability);
      m.common_a = rep.common_a;
      m.common_b = rep.common_b;
      m.correspondences = static_cast<int>(rep.correspondences.size());
      m.repeatability_pct = rep.RepeatabilityPercent();
      const auto t1 = Clock::now();
      const std::vector<cv::DMatch> matches = MutualNearestMatches(descriptors[a], descriptors[b], detectors[d].norm);
      m.matching = MatchingScore(FindCommonPart(described[a], described[b], pair.H, size_a, size_b), matches,
                                 params.repeatability);
      m.homography = EstimateHomography(described[a], described[b], matches, pair.H, size_a, params.homography);
      results[d].pairs.push_back(m);
      s_geometry += std::chrono::duration<double>(t1 - t0).count();
      s_match += std::chrono::duration<double>(Clock::now() - t1).count();
    }
    if (progress) {
      *progress << "  measured " << detectors[d].name << " on " << set.pairs.size() << " pairs (descriptors "
                << static_cast<int>(s_describe * 10 + 0.5) / 10.0 << " s, tracking and overlap "
                << static_cast<int>(s_geometry * 10 + 0.5) / 10.0 << " s, matching "
                << static_cast<int>(s_match * 10 + 0.5) / 10.0 << " s)" << std::endl;
    }
  }
  return results;
}

}  // namespace boomerang::tools::detector_bench

#include "tools/detector_bench/detector_registry.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "nav/vision/star_detector.h"
#include "rig/base/bad_input.h"
#if BOOMERANG_HAVE_XFEATURES2D
#include <opencv2/xfeatures2d.hpp>
#endif

namespace boomerang::tools::detector_bench {
namespace {

constexpr int kOrbPatch = 31;  // ORB's patch size and edge threshold, px

// ORB's orientation (intensity centroid over a disc of radius 15), degrees in [0, 360).
float IntensityCentroidAngleDeg(const cv::Mat& grey, cv::Point2f pt) {
  constexpr int kRadius = kOrbPatch / 2;
  const int cx = cvRound(pt.x), cy = cvRound(pt.y);
  double m01 = 0.0, m10 = 0.0;
  for (int v = -kRadius; v <= kRadius; ++v) {
    const int du = static_cast<int>(std::sqrt(static_cast<double>(kRadius * kRadius - v * v)));
    const std::uint8_t* row = grey.ptr<std::uint8_t>(cy + v);
    for (int u = -du; u <= du; ++u) {
      m10 += u * static_cast<double>(row[cx + u]);
      m01 += v * static_cast<double>(row[cx + u]);
    }
  }
  double deg = std::atan2(m01, m10) * 180.0 / CV_PI;
  if (deg < 0.0) deg += 360.0;
  return static_cast<float>(deg);
}

std::string NameList() {
  std::string s;
  for (const std::string& n : DetectorNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::string BenchDetector::DescriptorName() const { return own_descriptor ? "own" : "ORB (borrowed)"; }

const std::vector<std::string>& DetectorNames() {
  static const std::vector<std::string> names = {"FAST", "GFTT",  "SIFT",  "SURF",  "MSER", "STAR",
                                                 "ORB",  "AGAST", "BRISK", "AKAZE", "KAZE", "HARRIS"};
  return names;
}

bool InPaperTable(const std::string& name) {
  static const std::vector<std::string> paper = {"FAST", "GFTT", "SIFT", "SURF", "MSER", "STAR", "ORB"};
  return std::find(paper.begin(), paper.end(), name) != paper.end();
}

BenchDetector MakeDetector(const std::string& name) {
  BenchDetector d;
  d.name = name;
  if (name == "FAST") {
    d.detector = cv::FastFeatureDetector::create();
  } else if (name == "GFTT") {
    d.detector = cv::GFTTDetector::create();
  } else if (name == "SIFT") {
    d.detector = cv::SIFT::create();
    d.own_descriptor = true;
    d.norm = cv::NORM_L2;
  } else if (name == "SURF") {
#if BOOMERANG_HAVE_XFEATURES2D
    try {
      d.detector = cv::xfeatures2d::SURF::create();
      d.own_descriptor = true;
      d.norm = cv::NORM_L2;
    } catch (const cv::Exception& e) {
      // xfeatures2d built without OPENCV_ENABLE_NONFREE.
      d.unavailable = std::string("unavailable in this OpenCV build (") + e.err + ")";
    }
#else
    d.unavailable = "unavailable in this OpenCV build";
#endif
  } else if (name == "MSER") {
    d.detector = cv::MSER::create();
  } else if (name == "STAR") {
    d.detector = nav::StarDetector::create();
  } else if (name == "ORB") {
    d.detector = cv::ORB::create();
    d.own_descriptor = true;
  } else if (name == "AGAST") {
    d.detector = cv::AgastFeatureDetector::create();
  } else if (name == "BRISK") {
    d.detector = cv::BRISK::create();
    d.own_descriptor = true;
  } else if (name == "AKAZE") {
    d.detector = cv::AKAZE::create();
    d.own_descriptor = true;
  } else if (name == "KAZE") {
    d.detector = cv::KAZE::create();
    d.own_descriptor = true;
    d.norm = cv::NORM_L2;
  } else if (name == "HARRIS") {
    // GFTT's defaults with the Harris measure instead of the smaller eigenvalue.
    d.detector = cv::GFTTDetector::create(1000, 0.01, 1.0, 3, true, 0.04);
  } else {
    throw std::invalid_argument("unknown detector '" + name + "'; valid: " + NameList());
  }
  return d;
}

std::vector<std::string> ParseDetectorList(const std::string& list) {
  std::string upper = list;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  if (upper.empty() || upper == "ALL") return DetectorNames();
  std::vector<std::string> out;
  std::stringstream in(upper);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }), item.end());
    if (item.empty()) continue;
    const auto& names = DetectorNames();
    if (std::find(names.begin(), names.end(), item) == names.end()) {
      throw BadInput("--detectors: unknown detector '" + item + "'; valid: " + NameList());
    }
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw BadInput("--detectors: no detector named in '" + list + "'");
  return out;
}

void Describe(const BenchDetector& detector, const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints,
              cv::Mat& descriptors) {
  if (detector.own_descriptor) {
    detector.detector->compute(grey, keypoints, descriptors);
    return;
  }
  // Only points ORB can describe (its edge threshold), at level 0 with its orientation.
  std::vector<cv::KeyPoint> kept;
  kept.reserve(keypoints.size());
  for (const cv::KeyPoint& kp : keypoints) {
    const float x = kp.pt.x, y = kp.pt.y;
    if (x < kOrbPatch || y < kOrbPatch || x >= grey.cols - kOrbPatch || y >= grey.rows - kOrbPatch) continue;
    cv::KeyPoint k = kp;
    k.octave = 0;
    k.size = static_cast<float>(kOrbPatch);
    k.angle = IntensityCentroidAngleDeg(grey, kp.pt);
    k.class_id = static_cast<int>(kept.size());
    kept.push_back(k);
  }
  static thread_local cv::Ptr<cv::ORB> orb = cv::ORB::create();
  descriptors.release();
  if (!kept.empty()) orb->compute(grey, kept, descriptors);
  // Give back the detector's own geometry (size, angle) for the region overlap.
  std::vector<cv::KeyPoint> out;
  out.reserve(kept.size());
  std::vector<cv::KeyPoint> original;
  original.reserve(kept.size());
  for (const cv::KeyPoint& kp : keypoints) {
    const float x = kp.pt.x, y = kp.pt.y;
    if (x < kOrbPatch || y < kOrbPatch || x >= grey.cols - kOrbPatch || y >= grey.rows - kOrbPatch) continue;
    original.push_back(kp);
  }
  for (const cv::KeyPoint& k : kept) out.push_back(original[static_cast<std::size_t>(k.class_id)]);
  keypoints = std::move(out);
}

}  // namespace boomerang::tools::detector_bench

#include "nav/vision/feature_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "nav/vision/star_detector.h"

namespace boomerang::nav {
namespace {

// Strongest first; ties broken by position so the order never depends on the detector's.
bool Stronger(const cv::KeyPoint& a, const cv::KeyPoint& b) {
  if (a.response != b.response) return a.response > b.response;
  if (a.pt.y != b.pt.y) return a.pt.y < b.pt.y;
  if (a.pt.x != b.pt.x) return a.pt.x < b.pt.x;
  if (a.size != b.size) return a.size > b.size;
  return a.octave < b.octave;
}

// ORB's orientation (intensity centroid over its 31 px patch), for keypoints of detectors
// that give none or another convention: the descriptor is then rotation invariant.
float IntensityCentroidAngleDeg(const cv::Mat& grey, cv::Point2f pt) {
  constexpr int kRadius = 15;
  const int cx = cvRound(pt.x), cy = cvRound(pt.y);
  double m01 = 0.0, m10 = 0.0;
  for (int v = -kRadius; v <= kRadius; ++v) {
    const int du = static_cast<int>(std::sqrt(static_cast<double>(kRadius * kRadius - v * v)));
    const std::uint8_t* row = grey.ptr<std::uint8_t>(cy + v);
    for (int u = -du; u <= du; ++u) {
      const double i = row[cx + u];
      m10 += u * i;
      m01 += v * i;
    }
  }
  double deg = std::atan2(m01, m10) * 180.0 / CV_PI;
  if (deg < 0.0) deg += 360.0;
  return static_cast<float>(deg);
}

std::string NameList() {
  std::string s;
  for (const std::string& n : FeatureDetector::DetectorNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

const std::vector<std::string>& FeatureDetector::DetectorNames() { return kDetectorNames; }

FeatureDetector::FeatureDetector(const FeatureDetectorParams& params) : params_(params) {
  ValidateParams("detector", params);
  // Candidates before thinning: enough that thinning and the grid still find max_features.
  const int candidates = std::min(4 * params.max_features, 400000);
  fast_threshold_ = params.fast_threshold;
  max_candidates_ = candidates;
  orb_ = cv::ORB::create(candidates, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, params.fast_threshold);
  const std::string& n = params.name;
  if (n == "ORB") {
    detector_ = orb_;
  } else if (n == "FAST") {
    detector_ = cv::FastFeatureDetector::create();
  } else if (n == "GFTT") {
    detector_ = cv::GFTTDetector::create(candidates);
  } else if (n == "SIFT") {
    detector_ = cv::SIFT::create(candidates);
  } else if (n == "MSER") {
    detector_ = cv::MSER::create();
  } else if (n == "AGAST") {
    detector_ = cv::AgastFeatureDetector::create();
  } else if (n == "BRISK") {
    detector_ = cv::BRISK::create();
  } else if (n == "AKAZE") {
    detector_ = cv::AKAZE::create();
  } else if (n == "KAZE") {
    detector_ = cv::KAZE::create();
  } else if (n == "STAR") {
    detector_ = StarDetector::create();
  } else if (n == "HARRIS") {
    // GFTT's defaults with the Harris corner measure instead of the smaller eigenvalue.
    detector_ = cv::GFTTDetector::create(candidates, 0.01, 1.0, 3, true, 0.04);
  } else {
    throw std::invalid_argument("FeatureDetectorParams.name '" + n + "' is unknown; valid: " + NameList());
  }
}

std::vector<cv::KeyPoint> FeatureDetector::Select(std::vector<cv::KeyPoint> candidates, cv::Size size) const {
  std::sort(candidates.begin(), candidates.end(), Stronger);
  const int cells = params_.grid_cols * params_.grid_rows;
  const int per_cell = std::max(1, params_.max_features / cells);
  std::vector<int> cell_count(static_cast<std::size_t>(cells), 0);
  // Thinning looks up kept points in buckets of min_distance_px: only the 3x3 around.
  const double d = params_.min_distance_px;
  const double bucket = std::max(d, 1.0);
  const int bcols = static_cast<int>(size.width / bucket) + 1;
  const int brows = static_cast<int>(size.height / bucket) + 1;
  std::vector<std::vector<cv::Point2f>> buckets(d > 0.0 ? static_cast<std::size_t>(bcols * brows) : 0);

  std::vector<cv::KeyPoint> kept;
  for (const cv::KeyPoint& kp : candidates) {
    if (static_cast<int>(kept.size()) >= params_.max_features) break;
    const float x = kp.pt.x, y = kp.pt.y;
    if (x < kBorderPx || y < kBorderPx || x >= size.width - kBorderPx || y >= size.height - kBorderPx) continue;
    const int gc = std::min(params_.grid_cols - 1, static_cast<int>(x * params_.grid_cols / size.width));
    const int gr = std::min(params_.grid_rows - 1, static_cast<int>(y * params_.grid_rows / size.height));
    int& count = cell_count[static_cast<std::size_t>(gr * params_.grid_cols + gc)];
    if (count >= per_cell) continue;
    if (d > 0.0) {
      const int bc = static_cast<int>(x / bucket), br = static_cast<int>(y / bucket);
      bool too_close = false;
      for (int r = std::max(0, br - 1); r <= std::min(brows - 1, br + 1) && !too_close; ++r) {
        for (int c = std::max(0, bc - 1); c <= std::min(bcols - 1, bc + 1) && !too_close; ++c) {
          for (const cv::Point2f& q : buckets[static_cast<std::size_t>(r * bcols + c)]) {
            const double dx = q.x - x, dy = q.y - y;
            if (dx * dx + dy * dy < d * d) {
              too_close = true;
              break;
            }
          }
        }
      }
      if (too_close) continue;
      buckets[static_cast<std::size_t>(br * bcols + bc)].push_back(kp.pt);
    }
    ++count;
    kept.push_back(kp);
  }
  return kept;
}

Features FeatureDetector::Detect(const cv::Mat& image, const cv::Mat& mask) {
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC1) {
    grey_ = image;
  } else {
    throw std::invalid_argument("FeatureDetector: image must be CV_8UC1 or CV_8UC3");
  }
  std::vector<cv::KeyPoint> candidates;
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != grey_.size())) {
    throw std::invalid_argument("FeatureDetector: mask must be CV_8UC1 of the image's size");
  }
  // ORB would resize the mask for each pyramid level, with the same exact-linear resize
  // as the image: that cost more than the masked-out corners save. It detects on the
  // whole frame and the mask filters after. Others may not honour a mask at all.
  const bool orb = params_.name == "ORB";
  detector_->detect(grey_, candidates, orb ? cv::Mat() : mask);
  const auto detected = static_cast<int>(candidates.size());
  if (!mask.empty()) cv::KeyPointsFilter::runByPixelsMask(candidates, mask);
  if (params_.adapt_fast_threshold && orb) {
    const int n = detected;  // against ORB's own budget, masked-out corners included
    if (n >= max_candidates_) {
      fast_threshold_ = std::min(params_.max_fast_threshold, fast_threshold_ + 2);
    } else if (2 * n < 3 * params_.max_features) {
      fast_threshold_ = std::max(params_.min_fast_threshold, fast_threshold_ - 2);
    }
    orb_->setFastThreshold(fast_threshold_);
  }
  Features out;
  out.keypoints = Select(std::move(candidates), grey_.size());
  if (params_.name != "ORB") {
    // ORB descriptors on another detector's points: ORB's level 0 and its orientation.
    for (cv::KeyPoint& kp : out.keypoints) {
      kp.octave = 0;
      kp.size = 31.0f;
      kp.angle = IntensityCentroidAngleDeg(grey_, kp.pt);
    }
  }
  if (out.keypoints.empty()) {
    out.descriptors.create(0, 32, CV_8UC1);
    return out;
  }
  orb_->compute(grey_, out.keypoints, out.descriptors);
  // ORB returns its points grouped by pyramid level: back to strongest first.
  std::vector<int> order(out.keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return Stronger(out.keypoints[static_cast<std::size_t>(a)], out.keypoints[static_cast<std::size_t>(b)]);
  });
  Features sorted;
  sorted.descriptors.create(static_cast<int>(order.size()), out.descriptors.cols, CV_8UC1);
  sorted.keypoints.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.keypoints.push_back(out.keypoints[static_cast<std::size_t>(order[i])]);
    out.descriptors.row(order[i]).copyTo(sorted.descriptors.row(static_cast<int>(i)));
  }
  return sorted;
}

}  // namespace boomerang::nav

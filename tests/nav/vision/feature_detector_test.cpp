#include "nav/vision/feature_detector.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace boomerang::nav {
namespace {

// Deterministic texture: many filled rectangles and circles of random grey (own LCG, so
// the image never depends on a library's random generator). `blank_right`: the right
// half stays flat grey (no texture, so no points there).
cv::Mat TexturedImage(int width, int height, std::uint32_t seed, bool blank_right = false) {
  cv::Mat img(height, width, CV_8UC1, cv::Scalar(128));
  std::uint32_t s = seed;
  const auto next = [&](int n) {
    s = s * 1664525u + 1013904223u;
    return static_cast<int>((s >> 8) % static_cast<std::uint32_t>(n));
  };
  const int shapes = width * height / 150;
  for (int i = 0; i < shapes; ++i) {
    const cv::Point c(next(width), next(height));
    const int r = 2 + next(10);
    const cv::Scalar grey(next(256));
    if (next(2) == 0) {
      cv::rectangle(img, c, c + cv::Point(r, r + next(6)), grey, cv::FILLED);
    } else {
      cv::circle(img, c, r, grey, cv::FILLED);
    }
  }
  if (blank_right) img(cv::Rect(width / 2, 0, width - width / 2, height)).setTo(cv::Scalar(128));
  return img;
}

int GridCell(const cv::KeyPoint& kp, const FeatureDetectorParams& p, cv::Size size) {
  const int c = std::min(p.grid_cols - 1, static_cast<int>(kp.pt.x * p.grid_cols / size.width));
  const int r = std::min(p.grid_rows - 1, static_cast<int>(kp.pt.y * p.grid_rows / size.height));
  return r * p.grid_cols + c;
}

}  // namespace

TEST_CASE("FeatureDetector bounds the count and gives one ORB descriptor per point", "[nav][vision][features]") {
  const cv::Mat img = TexturedImage(640, 480, 1);
  for (int max : {40, 200, 1000}) {
    FeatureDetectorParams p;
    p.max_features = max;
    FeatureDetector detector(p);
    const Features f = detector.Detect(img);
    CHECK(static_cast<int>(f.keypoints.size()) <= max);
    CHECK(static_cast<int>(f.keypoints.size()) >= max / 2);  // the texture has plenty
    CHECK(f.descriptors.rows == static_cast<int>(f.keypoints.size()));
    CHECK(f.descriptors.cols == 32);
    CHECK(f.descriptors.type() == CV_8UC1);
    for (std::size_t i = 1; i < f.keypoints.size(); ++i) CHECK(f.keypoints[i - 1].response >= f.keypoints[i].response);
  }
}

TEST_CASE("FeatureDetector thinning keeps no two points closer than min_distance_px", "[nav][vision][features]") {
  const cv::Mat img = TexturedImage(640, 480, 2);
  const auto closest = [](const Features& f) {
    double best = 1e9;
    for (std::size_t i = 0; i < f.keypoints.size(); ++i) {
      for (std::size_t j = i + 1; j < f.keypoints.size(); ++j) {
        best = std::min(best, static_cast<double>(cv::norm(f.keypoints[i].pt - f.keypoints[j].pt)));
      }
    }
    return best;
  };
  FeatureDetectorParams p;
  p.max_features = 600;
  p.min_distance_px = 0.0;
  const double unthinned = closest(FeatureDetector(p).Detect(img));
  CHECK(unthinned < 3.0);  // ORB alone clusters points (several pyramid levels, one corner)
  for (double d : {5.0, 12.0, 25.0}) {
    p.min_distance_px = d;
    const Features f = FeatureDetector(p).Detect(img);
    REQUIRE(f.keypoints.size() > 20);
    CHECK(closest(f) >= d);
  }
}

TEST_CASE("FeatureDetector spreads points over every textured grid cell", "[nav][vision][features]") {
  FeatureDetectorParams p;
  p.max_features = 240;
  p.grid_cols = 6;
  p.grid_rows = 4;
  const int per_cell = p.max_features / (p.grid_cols * p.grid_rows);
  const cv::Size size(640, 480);
  // Texture only on the left: the strongest points of an unspread detector could all sit
  // in a few cells; here each textured cell gets its share and the blank ones none.
  const cv::Mat img = TexturedImage(size.width, size.height, 3, true);
  const Features f = FeatureDetector(p).Detect(img);
  std::vector<int> count(static_cast<std::size_t>(p.grid_cols * p.grid_rows), 0);
  for (const cv::KeyPoint& kp : f.keypoints) ++count[static_cast<std::size_t>(GridCell(kp, p, size))];
  for (int r = 0; r < p.grid_rows; ++r) {
    for (int c = 0; c < p.grid_cols; ++c) {
      const int n = count[static_cast<std::size_t>(r * p.grid_cols + c)];
      INFO("cell " << c << ", " << r << ": " << n);
      CHECK(n <= per_cell);
      if (c < p.grid_cols / 2) {
        CHECK(n >= per_cell / 2);
      } else {
        CHECK(n == 0);
      }
    }
  }
}

TEST_CASE("FeatureDetector is deterministic and treats BGR like grey", "[nav][vision][features]") {
  const cv::Mat grey = TexturedImage(640, 480, 4);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  FeatureDetector a, b;
  const Features fa = a.Detect(grey);
  const Features fb = b.Detect(bgr);
  const Features fa2 = a.Detect(grey);
  REQUIRE(fa.keypoints.size() > 100);
  for (const Features* other : {&fb, &fa2}) {
    REQUIRE(other->keypoints.size() == fa.keypoints.size());
    for (std::size_t i = 0; i < fa.keypoints.size(); ++i) {
      CHECK(other->keypoints[i].pt == fa.keypoints[i].pt);
      CHECK(other->keypoints[i].response == fa.keypoints[i].response);
    }
    CHECK(cv::norm(other->descriptors, fa.descriptors, cv::NORM_HAMMING) == 0.0);
  }
}

TEST_CASE("FeatureDetector runs every named OpenCV detector with ORB descriptors", "[nav][vision][features]") {
  const cv::Mat img = TexturedImage(240, 180, 5);
  for (const std::string& name : FeatureDetector::DetectorNames()) {
    INFO(name);
    FeatureDetectorParams p;
    p.name = name;
    p.max_features = 60;
    p.grid_cols = 3;
    p.grid_rows = 2;
    FeatureDetector detector(p);
    const Features f = detector.Detect(img);
    CHECK(f.keypoints.size() > 5);
    CHECK(static_cast<int>(f.keypoints.size()) <= p.max_features);
    CHECK(f.descriptors.rows == static_cast<int>(f.keypoints.size()));
    CHECK(f.descriptors.cols == 32);
  }
}

TEST_CASE("FeatureDetector rejects an unknown detector, naming the valid ones", "[nav][vision][features]") {
  FeatureDetectorParams p;
  p.name = "SURF";
  using Catch::Matchers::Contains;
  CHECK_THROWS_AS(FeatureDetector(p), boomerang::ParamError);
  CHECK_THROWS_WITH(FeatureDetector(p), Contains("SURF") && Contains("ORB") && Contains("KAZE") && Contains("AGAST"));
  p = {};
  p.max_features = 0;
  CHECK_THROWS_AS(FeatureDetector(p), boomerang::ParamError);
  FeatureDetector ok;
  CHECK_THROWS_AS(ok.Detect(cv::Mat(10, 10, CV_32FC1)), std::invalid_argument);
}

}  // namespace boomerang::nav

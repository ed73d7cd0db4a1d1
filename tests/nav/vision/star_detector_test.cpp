#include "nav/vision/star_detector.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "nav/vision/feature_detector.h"

namespace boomerang::nav {
namespace {

// Filled rectangles and circles of random grey (own LCG: never a library's generator),
// blurred so the filter responses have no exact ties.
cv::Mat Texture(int size, std::uint32_t seed) {
  cv::Mat img(size, size, CV_8UC1, cv::Scalar(128));
  std::uint32_t s = seed;
  const auto next = [&](int n) {
    s = s * 1664525u + 1013904223u;
    return static_cast<int>((s >> 8) % static_cast<std::uint32_t>(n));
  };
  for (int i = 0; i < size * size / 400; ++i) {
    const cv::Point c(next(size), next(size));
    const int r = 2 + next(12);
    const cv::Scalar grey(next(256));
    if (next(2) == 0) {
      cv::rectangle(img, c, c + cv::Point(r, r + next(8)), grey, cv::FILLED);
    } else {
      cv::circle(img, c, r, grey, cv::FILLED);
    }
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.5);
  return img;
}

int ScaleIndexOfSize(const StarDetector& star, float size) {
  for (std::size_t i = 0; i < star.scales().size(); ++i) {
    if (star.scales()[i].OuterWidth() == static_cast<int>(size)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

TEST_CASE("STAR octagon sums match a brute-force convolution at every scale", "[nav][vision][star]") {
  const cv::Mat img = Texture(160, 7);
  StarDetector star;
  REQUIRE(star.scales().size() == 11);  // max_size 45: outer widths 9 .. 91
  CHECK(star.scales().front().OuterWidth() == 9);
  CHECK(star.scales().back().OuterWidth() == 91);
  for (int i = 0; i < static_cast<int>(star.scales().size()); ++i) {
    const StarScale& s = star.scales()[static_cast<std::size_t>(i)];
    const cv::Mat inner = StarDetector::OctagonMask(s.inner_m, s.inner_n);
    const cv::Mat outer = StarDetector::OctagonMask(s.outer_m, s.outer_n);
    CHECK(cv::countNonZero(inner) == StarDetector::OctagonArea(s.inner_m, s.inner_n));
    CHECK(cv::countNonZero(outer) == StarDetector::OctagonArea(s.outer_m, s.outer_n));
    // Kernel: +1/A_in on the inner octagon, -1/A_ring on the ring around it.
    const int w = s.OuterWidth(), off = (w - s.InnerWidth()) / 2;
    cv::Mat in_full(w, w, CV_8UC1, cv::Scalar(0));
    inner.copyTo(in_full(cv::Rect(off, off, inner.cols, inner.rows)));
    cv::Mat kernel(w, w, CV_64FC1, cv::Scalar(0));
    const double a_in = cv::countNonZero(inner), a_ring = cv::countNonZero(outer) - a_in;
    for (int r = 0; r < w; ++r) {
      for (int c = 0; c < w; ++c) {
        if (in_full.at<std::uint8_t>(r, c)) {
          kernel.at<double>(r, c) = 1.0 / a_in;
        } else if (outer.at<std::uint8_t>(r, c)) {
          kernel.at<double>(r, c) = -1.0 / a_ring;
        }
      }
    }
    cv::Mat expected;
    cv::filter2D(img, expected, CV_64F, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
    const cv::Mat got = star.Response(img, i);
    const int reach = s.Reach();
    const cv::Rect inside(reach, reach, img.cols - 2 * reach, img.rows - 2 * reach);
    cv::Mat got64;
    got(inside).convertTo(got64, CV_64F);
    INFO("scale " << i << " outer width " << w);
    CHECK(cv::norm(got64, expected(inside), cv::NORM_INF) < 1e-3);
  }
}

TEST_CASE("STAR finds a blob at its centre and at the scale of its size", "[nav][vision][star]") {
  StarDetector star;
  // Disc diameters equal to inner octagon widths 7, 11, 15, 21, 27 (scales 2, 4, 6, 7, 8).
  const std::vector<std::pair<int, int>> radius_and_scale = {{3, 2}, {5, 4}, {7, 6}, {10, 7}, {13, 8}};
  for (const auto& [radius, expected_scale] : radius_and_scale) {
    for (const bool bright : {true, false}) {
      cv::Mat img(256, 256, CV_8UC1, cv::Scalar(bright ? 60 : 200));
      cv::circle(img, cv::Point(128, 128), radius, cv::Scalar(bright ? 200 : 60), cv::FILLED);
      std::vector<cv::KeyPoint> kps;
      star.detect(img, kps);
      INFO("radius " << radius << (bright ? " bright" : " dark"));
      REQUIRE(!kps.empty());
      const cv::KeyPoint& best = kps.front();
      CHECK(std::abs(best.pt.x - 128.0f) <= 1.0f);
      CHECK(std::abs(best.pt.y - 128.0f) <= 1.0f);
      CHECK(std::abs(ScaleIndexOfSize(star, best.size) - expected_scale) <= 1);
      CHECK(best.response > 100.0f);  // centre minus surround: 140 grey levels at best
      CHECK(best.octave == 0);
    }
  }
  // Flat: nothing.
  std::vector<cv::KeyPoint> none;
  star.detect(cv::Mat(200, 200, CV_8UC1, cv::Scalar(90)), none);
  CHECK(none.empty());
}

TEST_CASE("STAR rejects the middle of a line but keeps a blob beside it", "[nav][vision][star]") {
  cv::Mat img(256, 320, CV_8UC1, cv::Scalar(60));
  cv::rectangle(img, cv::Point(40, 125), cv::Point(280, 131), cv::Scalar(200), cv::FILLED);  // 7 px bar
  cv::circle(img, cv::Point(160, 200), 5, cv::Scalar(200), cv::FILLED);
  StarDetector star;
  std::vector<cv::KeyPoint> kps;
  star.detect(img, kps);
  int on_bar = 0, on_blob = 0;
  for (const cv::KeyPoint& kp : kps) {
    if (kp.pt.x > 90 && kp.pt.x < 230 && std::abs(kp.pt.y - 128.0f) < 12.0f) ++on_bar;
    if (cv::norm(kp.pt - cv::Point2f(160, 200)) <= 1.5) ++on_blob;
  }
  CHECK(on_bar == 0);
  CHECK(on_blob == 1);

  // With the line tests switched off (largest thresholds) the bar gives responses above
  // threshold all along: they are then only thinned by the non-maximum suppression.
  StarDetectorParams loose;
  loose.line_threshold_projected = 1000.0;
  loose.line_threshold_binarized = 1000.0;
  StarDetector no_lines(loose);
  std::vector<cv::KeyPoint> more;
  no_lines.detect(img, more);
  CHECK(more.size() >= kps.size());
}

TEST_CASE("STAR is invariant to a 90-degree rotation of the image", "[nav][vision][star]") {
  const cv::Mat img = Texture(512, 3);
  cv::Mat rotated;
  cv::rotate(img, rotated, cv::ROTATE_90_CLOCKWISE);  // (x, y) -> (rows - 1 - y, x)
  StarDetector star;
  std::vector<cv::KeyPoint> a, b;
  star.detect(img, a);
  star.detect(rotated, b);
  REQUIRE(a.size() >= 50);
  int same = 0;
  for (const cv::KeyPoint& ka : a) {
    const cv::Point2f expected(static_cast<float>(img.rows - 1) - ka.pt.y, ka.pt.x);
    for (const cv::KeyPoint& kb : b) {
      if (kb.pt == expected && kb.size == ka.size && std::abs(kb.response - ka.response) < 1e-3f) {
        ++same;
        break;
      }
    }
  }
  INFO(a.size() << " keypoints, " << b.size() << " after rotation, " << same << " identical");
  CHECK(same >= static_cast<int>(0.99 * static_cast<double>(a.size())));
  CHECK(std::abs(static_cast<int>(a.size()) - static_cast<int>(b.size())) <= static_cast<int>(a.size()) / 100 + 1);
}

TEST_CASE("STAR is a detect-only cv::Feature2D and FeatureDetector selects it by name", "[nav][vision][star]") {
  cv::Ptr<cv::Feature2D> f = StarDetector::create();
  CHECK(f->getDefaultName() == "Feature2D.STAR");
  const cv::Mat img = Texture(256, 5);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  CHECK_THROWS_AS(f->detectAndCompute(img, cv::noArray(), kps, desc), cv::Exception);
  // A mask keeps only what lies in it.
  cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 128, 256)).setTo(255);
  f->detect(img, kps, mask);
  REQUIRE(!kps.empty());
  for (const cv::KeyPoint& kp : kps) CHECK(kp.pt.x < 128.0f);
  StarDetectorParams too_big;
  too_big.max_size = 50;
  CHECK_THROWS_AS(StarDetector(too_big), boomerang::ParamError);

  for (const char* name : {"STAR", "HARRIS"}) {
    FeatureDetectorParams p;
    p.name = name;
    FeatureDetector detector(p);
    const Features features = detector.Detect(Texture(512, 9));
    INFO(name);
    CHECK(features.keypoints.size() > 20);
    CHECK(features.descriptors.rows == static_cast<int>(features.keypoints.size()));
  }
}

}  // namespace boomerang::nav

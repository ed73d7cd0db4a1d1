#include "tools/detector_bench/matching.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <opencv2/features2d.hpp>

#include "rig/base/rng.h"

namespace boomerang::tools::detector_bench {
namespace {

cv::Mat RandomDescriptors(int rows, int cols, int type, std::uint64_t seed) {
  Rng rng(seed);
  cv::Mat m(rows, cols, type);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (type == CV_8UC1) {
        m.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(rng.UniformInt(256));
      } else {
        m.at<float>(r, c) = static_cast<float>(rng.Uniform(0.0, 1.0));
      }
    }
  }
  return m;
}

void CheckSameAsOpenCv(const cv::Mat& a, const cv::Mat& b, int norm) {
  std::vector<cv::DMatch> expected;
  cv::BFMatcher(norm, true).match(a, b, expected);
  std::sort(expected.begin(), expected.end(),
            [](const cv::DMatch& x, const cv::DMatch& y) { return x.queryIdx < y.queryIdx; });
  const std::vector<cv::DMatch> got = MutualNearestMatches(a, b, norm);
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].queryIdx == expected[i].queryIdx);
    CHECK(got[i].trainIdx == expected[i].trainIdx);
  }
}

}  // namespace

TEST_CASE("Mutual nearest neighbours agree with OpenCV's cross-checked brute force", "[rig][detector_bench]") {
  // b: a's rows shuffled and perturbed, plus distractors.
  for (const int type : {CV_8UC1, CV_32FC1}) {
    const int cols = type == CV_8UC1 ? 32 : 128;
    const int norm = type == CV_8UC1 ? cv::NORM_HAMMING : cv::NORM_L2;
    const cv::Mat a = RandomDescriptors(150, cols, type, 1);
    cv::Mat b = RandomDescriptors(220, cols, type, 2);
    for (int i = 0; i < 100; ++i) a.row(i).copyTo(b.row((i * 7) % 220));
    CheckSameAsOpenCv(a, b, norm);
    const std::vector<cv::DMatch> m = MutualNearestMatches(a, b, norm);
    int exact = 0;
    for (const cv::DMatch& d : m) exact += (d.queryIdx < 100 && d.trainIdx == (d.queryIdx * 7) % 220);
    CHECK(exact == 100);
  }
  CHECK(MutualNearestMatches(cv::Mat(), cv::Mat(), cv::NORM_L2).empty());
  CHECK_THROWS_AS(MutualNearestMatches(cv::Mat(3, 32, CV_8UC1), cv::Mat(3, 16, CV_8UC1), cv::NORM_HAMMING),
                  std::invalid_argument);
}

TEST_CASE("Matching score counts matches in the common part whose regions overlap", "[rig][detector_bench]") {
  const cv::Matx33d I = cv::Matx33d::eye();
  std::vector<cv::KeyPoint> a, b;
  for (int i = 0; i < 10; ++i) {
    a.emplace_back(50.0f + 40.0f * i, 100.0f, 10.0f);
    b.emplace_back(50.0f + 40.0f * i, 100.0f, 10.0f);
  }
  const CommonPart part = FindCommonPart(a, b, I, {512, 512}, {512, 512});
  // Six right, two wrong (to the neighbour, 40 px away), and a's 9 -> b's 9.
  std::vector<cv::DMatch> matches;
  for (int i = 0; i < 6; ++i) matches.emplace_back(i, i, 0.0f);
  matches.emplace_back(6, 7, 0.0f);
  matches.emplace_back(7, 6, 0.0f);
  matches.emplace_back(9, 9, 0.0f);
  const MatchingScoreResult s = MatchingScore(part, matches);
  CHECK(s.common_a == 10);
  CHECK(s.matches == 9);
  CHECK(s.correct == 7);
  CHECK(s.ScorePercent() == Approx(70.0));
}

TEST_CASE("Homography accuracy from matches: exact, noisy and too few", "[rig][detector_bench]") {
  const cv::Matx33d H(0.9, -0.3, 120.0, 0.3, 0.9, -40.0, 1e-5, -2e-5, 1.0);
  std::vector<cv::KeyPoint> a, b;
  std::vector<cv::DMatch> m;
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const cv::Point2d p(rng.Uniform(20, 490), rng.Uniform(20, 490));
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
    a.emplace_back(cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)), 7.0f);
    // A quarter are wrong matches (outliers), the rest exact.
    const bool outlier = i % 4 == 0;
    b.emplace_back(cv::Point2f(static_cast<float>(outlier ? rng.Uniform(0, 511) : q[0] / q[2]),
                               static_cast<float>(outlier ? rng.Uniform(0, 511) : q[1] / q[2])),
                   7.0f);
    m.emplace_back(i, i, 0.0f);
  }
  const HomographyResult r = EstimateHomography(a, b, m, H, {512, 512});
  CHECK(r.estimated);
  CHECK(r.inliers >= 150);
  CHECK(r.corner_error_px < 0.05);
  CHECK(r.CorrectAt(1.0));
  // The same again: RANSAC is seeded, so the same bits.
  CHECK(EstimateHomography(a, b, m, H, {512, 512}).corner_error_px == r.corner_error_px);
  const HomographyResult few = EstimateHomography(a, b, {m.begin() + 1, m.begin() + 4}, H, {512, 512});
  CHECK_FALSE(few.estimated);
  CHECK_FALSE(few.CorrectAt(5.0));
}

}  // namespace boomerang::tools::detector_bench

#include "tools/detector_bench/matching.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "nav/mapping/hamming.h"
#include "tools/detector_bench/homography.h"

namespace boomerang::tools::detector_bench {

namespace {

// Nearest neighbour both ways in one pass over all pairs; on equal distances the lower
// index wins (strict <, ascending loops). `dist(i, j)` gives the distance.
template <typename T, typename Dist>
std::vector<cv::DMatch> Mutual(int na, int nb, Dist dist) {
  std::vector<T> row_best(static_cast<std::size_t>(na), std::numeric_limits<T>::max());
  std::vector<T> col_best(static_cast<std::size_t>(nb), std::numeric_limits<T>::max());
  std::vector<int> row_arg(static_cast<std::size_t>(na), -1), col_arg(static_cast<std::size_t>(nb), -1);
  dist(row_best, row_arg, col_best, col_arg);
  std::vector<cv::DMatch> out;
  for (int i = 0; i < na; ++i) {
    const int j = row_arg[static_cast<std::size_t>(i)];
    if (j >= 0 && col_arg[static_cast<std::size_t>(j)] == i) {
      out.emplace_back(i, j, static_cast<float>(row_best[static_cast<std::size_t>(i)]));  // L2: squared
    }
  }
  return out;
}

// Every row of a against every row of b: each row's best, and the columns' bests so far.
// Compiled with and without POPCNT (the loader picks: nav/mapping/hamming.h).
BOOMERANG_POPCNT_CLONES void HammingRows(const std::uint64_t* pa, const std::uint64_t* pb, int na, int nb, int words,
                                         std::vector<int>& rb, std::vector<int>& ra, std::vector<int>& cb,
                                         std::vector<int>& ca) {
  for (int i = 0; i < na; ++i) {
    const std::uint64_t* x = pa + static_cast<std::size_t>(i) * words;
    int best = std::numeric_limits<int>::max(), arg = -1;
    for (int j = 0; j < nb; ++j) {
      const int d = nav::HammingDistance(x, pb + static_cast<std::size_t>(j) * words, words);
      if (d < best) {
        best = d;
        arg = j;
      }
      if (d < cb[static_cast<std::size_t>(j)]) {
        cb[static_cast<std::size_t>(j)] = d;
        ca[static_cast<std::size_t>(j)] = i;
      }
    }
    rb[static_cast<std::size_t>(i)] = best;
    ra[static_cast<std::size_t>(i)] = arg;
  }
}

std::vector<cv::DMatch> MutualHamming(const cv::Mat& a, const cv::Mat& b) {
  const int words = (a.cols + 7) / 8;
  // Rows packed into 64-bit words (zero padded), so a distance is a few popcounts.
  const auto pack = [words](const cv::Mat& m) {
    std::vector<std::uint64_t> w(static_cast<std::size_t>(m.rows) * words, 0);
    for (int r = 0; r < m.rows; ++r) {
      std::memcpy(&w[static_cast<std::size_t>(r) * words], m.ptr<std::uint8_t>(r), static_cast<std::size_t>(m.cols));
    }
    return w;
  };
  const std::vector<std::uint64_t> pa = pack(a), pb = pack(b);
  return Mutual<int>(a.rows, b.rows,
                     [&](std::vector<int>& rb, std::vector<int>& ra, std::vector<int>& cb, std::vector<int>& ca) {
                       HammingRows(pa.data(), pb.data(), a.rows, b.rows, words, rb, ra, cb, ca);
                     });
}

// Squared L2 distances of one row of a to every row of b, with eight independent partial
// sums (GCC vector extension, then a fixed pairwise order): each lane does the same
// operations in the same order whatever the instruction set, so the AVX2 build (where
// the CPU has it) and the baseline SSE2 one give the same bits.
#define BOOMERANG_L2_ROWS(NAME, ATTR)                                                                \
  ATTR void NAME(const cv::Mat& a, const cv::Mat& b, std::vector<float>& rb, std::vector<int>& ra,   \
                 std::vector<float>& cb, std::vector<int>& ca) {                                     \
    typedef float v8 __attribute__((vector_size(32)));                                               \
    const int n = a.cols;                                                                            \
    for (int i = 0; i < a.rows; ++i) {                                                               \
      const float* x = a.ptr<float>(i);                                                              \
      float best = std::numeric_limits<float>::max();                                                \
      int arg = -1;                                                                                  \
      for (int j = 0; j < b.rows; ++j) {                                                             \
        const float* y = b.ptr<float>(j);                                                            \
        v8 acc = {0, 0, 0, 0, 0, 0, 0, 0};                                                           \
        int k = 0;                                                                                   \
        for (; k + 8 <= n; k += 8) {                                                                 \
          v8 u, v;                                                                                   \
          std::memcpy(&u, x + k, sizeof(u));                                                         \
          std::memcpy(&v, y + k, sizeof(v));                                                         \
          const v8 e = u - v;                                                                        \
          acc += e * e;                                                                              \
        }                                                                                            \
        float d = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7])); \
        for (; k < n; ++k) d += (x[k] - y[k]) * (x[k] - y[k]);                                       \
        if (d < best) {                                                                              \
          best = d;                                                                                  \
          arg = j;                                                                                   \
        }                                                                                            \
        if (d < cb[static_cast<std::size_t>(j)]) {                                                   \
          cb[static_cast<std::size_t>(j)] = d;                                                       \
          ca[static_cast<std::size_t>(j)] = i;                                                       \
        }                                                                                            \
      }                                                                                              \
      rb[static_cast<std::size_t>(i)] = best;                                                        \
      ra[static_cast<std::size_t>(i)] = arg;                                                         \
    }                                                                                                \
  }
BOOMERANG_L2_ROWS(L2RowsPlain, )
#if defined(__x86_64__) || defined(__i386__)
BOOMERANG_L2_ROWS(L2RowsAvx2, __attribute__((target("avx2"))))
#endif
#undef BOOMERANG_L2_ROWS

std::vector<cv::DMatch> MutualL2(const cv::Mat& a_in, const cv::Mat& b_in) {
  cv::Mat a, b;
  a_in.convertTo(a, CV_32F);
  b_in.convertTo(b, CV_32F);
  auto rows = &L2RowsPlain;
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx2")) rows = &L2RowsAvx2;
#endif
  return Mutual<float>(a.rows, b.rows,
                       [&](std::vector<float>& rb, std::vector<int>& ra, std::vector<float>& cb, std::vector<int>& ca) {
                         rows(a, b, rb, ra, cb, ca);
                       });
}

}  // namespace

std::vector<cv::DMatch> MutualNearestMatches(const cv::Mat& descriptors_a, const cv::Mat& descriptors_b, int norm) {
  if (descriptors_a.empty() || descriptors_b.empty()) return {};
  if (descriptors_a.cols != descriptors_b.cols || descriptors_a.type() != descriptors_b.type()) {
    throw std::invalid_argument("MutualNearestMatches: descriptors of different kinds");
  }
  if (norm == cv::NORM_HAMMING) {
    if (descriptors_a.type() != CV_8UC1) throw std::invalid_argument("MutualNearestMatches: Hamming needs CV_8UC1");
    return MutualHamming(descriptors_a, descriptors_b);
  }
  if (norm == cv::NORM_L2) return MutualL2(descriptors_a, descriptors_b);
  throw std::invalid_argument("MutualNearestMatches: norm must be NORM_HAMMING or NORM_L2");
}

double MatchingScoreResult::ScorePercent() const {
  const int denom = std::min(common_a, common_b);
  return denom > 0 ? 100.0 * correct / denom : 0.0;
}

MatchingScoreResult MatchingScore(const CommonPart& part, const std::vector<cv::DMatch>& matches,
                                  const RepeatabilityParams& params) {
  MatchingScoreResult result;
  result.common_a = part.common_a;
  result.common_b = part.common_b;
  for (const cv::DMatch& m : matches) {
    if (m.queryIdx < 0 || m.trainIdx < 0 || m.queryIdx >= static_cast<int>(part.a_common.size()) ||
        m.trainIdx >= static_cast<int>(part.b_common.size())) {
      throw std::invalid_argument("MatchingScore: a match refers to no keypoint");
    }
    if (!part.a_common[static_cast<std::size_t>(m.queryIdx)] || !part.b_common[static_cast<std::size_t>(m.trainIdx)]) {
      continue;
    }
    ++result.matches;
    if (PairOverlapError(part, m.queryIdx, m.trainIdx, params) <= params.max_overlap_error) ++result.correct;
  }
  return result;
}

HomographyResult EstimateHomography(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                                    const std::vector<cv::DMatch>& matches, const cv::Matx33d& H_true, cv::Size size_a,
                                    const HomographyParams& params) {
  ValidateParams("homography", params);
  HomographyResult result;
  result.matches = static_cast<int>(matches.size());
  result.corner_error_px = std::numeric_limits<double>::infinity();
  if (matches.size() < 4) return result;
  std::vector<cv::Point2f> pa, pb;
  pa.reserve(matches.size());
  pb.reserve(matches.size());
  for (const cv::DMatch& m : matches) {
    pa.push_back(a[static_cast<std::size_t>(m.queryIdx)].pt);
    pb.push_back(b[static_cast<std::size_t>(m.trainIdx)].pt);
  }
  cv::theRNG().state = params.ransac_seed;  // RANSAC's samples: the same every run
  cv::Mat inliers;
  cv::Mat H;
  try {
    H = cv::findHomography(pa, pb, cv::RANSAC, params.ransac_threshold_px, inliers, params.ransac_iterations, 0.995);
  } catch (const cv::Exception&) {
    H.release();
  }
  if (H.empty()) return result;
  cv::Matx33d Hm;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) Hm(r, c) = H.at<double>(r, c);
  }
  result.estimated = true;
  result.inliers = cv::countNonZero(inliers);
  result.corner_error_px = CornerError(Hm, H_true, size_a);
  if (!std::isfinite(result.corner_error_px)) result.estimated = false;
  return result;
}

}  // namespace boomerang::tools::detector_bench

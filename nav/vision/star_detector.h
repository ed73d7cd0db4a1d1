#pragma once
// STAR: the CenSurE detector (Agrawal, Konolige, Blas, "CenSurE: Center Surround
// Extremas for Realtime Feature Detection and Matching", ECCV 2008), written from the
// paper. Debian's OpenCV has no xfeatures2d, so OpenCV's StarDetector is not available;
// this one takes its name and its default parameters.
//
// How it detects:
//  1. Bi-level centre-surround filters: an inner octagon of weight 1/A_in minus the ring
//     between it and an outer octagon, of weight 1/(A_ring): the response is the mean grey
//     of the centre minus the mean grey of its surround (zero on flat ground, comparable
//     across scales). Octagon sums come from three integral images — the upright one and
//     two slanted ones (row prefix sums accumulated along each diagonal) — so any octagon
//     costs 12 look-ups, whatever its size.
//  2. Scales: the paper's seven octagon pairs (outer widths 9 to 35 px), continued with
//     near-regular octagons growing by about 1.27 per scale up to max_size.
//  3. Non-maximum suppression in scale-space: a keypoint is a maximum (or minimum) of
//     the response over a suppress_nonmax_size^2 window at its own and both adjacent
//     scales, with |response| above response_threshold. The smallest and largest scales
//     only serve as neighbours.
//  4. Line rejection: the scale-adapted Harris measure on the response itself (second
//     moment matrix of its gradient over a window proportional to the scale); points
//     with trace^2 / det above line_threshold_projected are edges, not blobs. The same
//     test on the gradients binarised to their signs (line_threshold_binarized) rejects
//     edges whose strength varies along them.
//
// Positions are integer pixels (pixel centres at integers, as OpenCV); KeyPoint::size is
// the outer octagon's width, response |centre - surround| in grey levels, octave 0, angle
// -1 (no orientation). Keypoints come strongest first. Deterministic; single-threaded.
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::nav {

struct StarDetectorParams {
  // Largest filter: the outer octagon reaches at most this far from the centre, px (as
  // OpenCV's maxSize, whose largest pattern at 45 reaches 45 px). With 45 the
  // outer octagons are 9, 11, 13, 17, 23, 27, 35, 45, 57, 71, 91 px wide.
  int max_size = 45;
  // Least |mean(centre) - mean(surround)| of a keypoint, grey levels (0-255).
  double response_threshold = 30.0;
  // Largest trace^2/det of the response's gradient moment matrix; more is an edge. The
  // ratio is 4 for a round blob.
  double line_threshold_projected = 10.0;
  // The same ratio with the gradient components replaced by their signs.
  double line_threshold_binarized = 8.0;
  // Side of the square window of the non-maximum suppression, px, odd.
  int suppress_nonmax_size = 5;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("max_size", max_size, "px", Range::Between(8, 45));
    a->Visit("response_threshold", response_threshold, "grey levels", Range::Between(0, 255));
    a->Visit("line_threshold_projected", line_threshold_projected, "", Range::Between(4, 1000));
    a->Visit("line_threshold_binarized", line_threshold_binarized, "", Range::Between(4, 1000));
    a->Visit("suppress_nonmax_size", suppress_nonmax_size, "px", Range::Between(3, 31));
    a->Check(suppress_nonmax_size % 2 == 1, "suppress_nonmax_size", "must be odd");
  }
};

// One scale of the filter bank: inner and outer octagons, each given as (m, n) — m the
// length of the horizontal and vertical sides, n the height of the 45-degree sides, so
// the octagon is m + 2n pixels wide. n = 0 is an m x m square.
struct StarScale {
  int inner_m = 0;
  int inner_n = 0;
  int outer_m = 0;
  int outer_n = 0;
  int InnerWidth() const { return inner_m + 2 * inner_n; }
  int OuterWidth() const { return outer_m + 2 * outer_n; }
  // Outer half-width: the filter reaches this far from its centre, px.
  int Reach() const { return (OuterWidth() - 1) / 2; }
};

class StarDetector : public cv::Feature2D {
 public:
  // Throws std::invalid_argument for params out of range.
  explicit StarDetector(const StarDetectorParams& params = {});
  static cv::Ptr<StarDetector> create(const StarDetectorParams& params = {});

  // Detection only: descriptors requested or useProvidedKeypoints throw cv::Exception
  // (StsNotImplemented). `image`: CV_8UC1, or CV_8UC3 BGR (converted to grey); an
  // optional CV_8UC1 mask keeps keypoints where it is non-zero.
  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool useProvidedKeypoints = false) override;
  cv::String getDefaultName() const override { return "Feature2D.STAR"; }

  // The filter bank these params use, smallest first.
  const std::vector<StarScale>& scales() const { return scales_; }
  const StarDetectorParams& params() const { return params_; }

  // Every scale the detector knows (the paper's seven, then the continuation).
  static const std::vector<StarScale>& AllScales();
  // Pixels inside an octagon (m, n) on the pixel grid: m^2 + 4mn + 2n^2 - 2n.
  static std::int64_t OctagonArea(int m, int n);
  // The octagon (m, n) as a (m + 2n) square CV_8UC1 mask, 1 inside (m odd).
  static cv::Mat OctagonMask(int m, int n);
  // The filter response of scales()[index] over `grey` (CV_8UC1): CV_32FC1, 0 where the
  // outer octagon does not fit in the image. For tests and pictures.
  cv::Mat Response(const cv::Mat& grey, int index);

 private:
  void BuildTables(const cv::Mat& grey);
  // One look-up of an octagon sum: sign * table[index of the pixel + offset].
  struct Tap {
    const std::int64_t* table;
    std::ptrdiff_t offset;
    int sign;
  };
  // The 4 (n = 0) or 12 look-ups that sum the octagon (m, n) around any pixel whose
  // octagon lies inside the image (the tables of the last BuildTables).
  std::vector<Tap> OctagonTaps(int m, int n) const;
  // Response of scale s where its outer octagon fits in the image; 0 elsewhere.
  void Responses(const StarScale& scale, cv::Mat& out) const;
  // Harris-measure line test on the response around (x, y), window (2 radius + 1)^2
  // clipped to where the response's gradient is defined (`reach` from the border).
  bool IsLine(const cv::Mat& response, int x, int y, int radius, int reach) const;

  StarDetectorParams params_;
  std::vector<StarScale> scales_;
  // Integral tables of the last image, (rows + 1) x (cols + 1), index (y + 1) * stride +
  // (x + 1) for pixel (x, y): upright integral S, and the row prefix sums accumulated
  // along the down-right (D) and the up-right (A) diagonals. Kept to reuse the memory.
  int rows_ = 0;
  int cols_ = 0;
  int stride_ = 0;
  std::vector<std::int64_t> integral_, diag_, anti_diag_, row_sum_;
  std::vector<cv::Mat> responses_;
  cv::Mat grey_;
};

}  // namespace boomerang::nav

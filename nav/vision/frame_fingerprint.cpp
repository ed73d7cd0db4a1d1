#include "nav/vision/frame_fingerprint.h"

#include <algorithm>
#include <cmath>

namespace boomerang::nav {

namespace {
constexpr int kStride = 7;  // every 7th byte of every 7th row: coprime with the channel count
}

FrameLook FrameFingerprint::Look(const cv::Mat& pixels) {
  FrameLook look;
  if (pixels.empty() || pixels.depth() != CV_8U) {
    has_last_ = false;
    return look;
  }
  std::uint64_t h = 14695981039346656037ULL;
  std::uint8_t lo = 255, hi = 0;
  double sum = 0.0, sum_sq = 0.0;
  std::int64_t n = 0;
  const int row_bytes = pixels.cols * pixels.channels();
  for (int r = 0; r < pixels.rows; r += kStride) {
    const std::uint8_t* row = pixels.ptr<std::uint8_t>(r);
    for (int c = 0; c < row_bytes; c += kStride) {
      h = (h ^ row[c]) * 1099511628211ULL;
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
      sum += row[c];
      sum_sq += static_cast<double>(row[c]) * row[c];
      ++n;
    }
  }
  look.repeats = has_last_ && h == last_ && hi > lo;
  last_ = h;
  has_last_ = true;
  if (n > 0) {
    look.mean_dn = sum / static_cast<double>(n);
    look.contrast_dn = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - look.mean_dn * look.mean_dn));
  }
  return look;
}

}  // namespace boomerang::nav

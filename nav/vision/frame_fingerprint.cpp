#include "nav/vision/frame_fingerprint.h"

#include <algorithm>

namespace boomerang::nav {

namespace {
constexpr int kStride = 7;  // every 7th byte of every 7th row: coprime with the channel count
}

bool FrameFingerprint::Repeats(const cv::Mat& pixels) {
  if (pixels.empty() || pixels.depth() != CV_8U) {
    has_last_ = false;
    return false;
  }
  std::uint64_t h = 14695981039346656037ULL;
  std::uint8_t lo = 255, hi = 0;
  const int row_bytes = pixels.cols * pixels.channels();
  for (int r = 0; r < pixels.rows; r += kStride) {
    const std::uint8_t* row = pixels.ptr<std::uint8_t>(r);
    for (int c = 0; c < row_bytes; c += kStride) {
      h = (h ^ row[c]) * 1099511628211ULL;
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
  }
  const bool repeats = has_last_ && h == last_ && hi > lo;
  last_ = h;
  has_last_ = true;
  return repeats;
}

}  // namespace boomerang::nav

#pragma once
// Whether a camera frame repeats the previous one bit for bit: a frozen camera or driver
// (the camera's fault `frozen`). A 64-bit FNV-1a hash of a sparse grid of bytes stands
// for the frame, so the test costs a few thousand reads. A uniform image (no-data fill
// beyond an orthophoto's edge, a black frame) never counts as a repeat: it is blind,
// not frozen, and says so elsewhere.
#include <cstdint>
#include <opencv2/core.hpp>

namespace boomerang::nav {

class FrameFingerprint {
 public:
  // The frame's fingerprint replaces the last; true when they are the same and the
  // frame is not uniform.
  bool Repeats(const cv::Mat& pixels);

 private:
  std::uint64_t last_ = 0;
  bool has_last_ = false;
};

}  // namespace boomerang::nav

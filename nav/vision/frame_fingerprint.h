#pragma once
// Whether a camera frame repeats the previous one bit for bit: a frozen camera or driver
// (the camera's fault `frozen`). A 64-bit FNV-1a hash of a sparse grid of bytes stands
// for the frame, so the test costs a few thousand reads. A uniform image (no-data fill
// beyond an orthophoto's edge, a black frame) never counts as a repeat: it is blind,
// not frozen, and says so elsewhere. The same bytes give the frame's brightness and
// contrast (a dark, overexposed or fogged lens).
#include <cstdint>
#include <opencv2/core.hpp>

namespace boomerang::nav {

// What one pass over the sparse grid says of a frame.
struct FrameLook {
  bool repeats = false;      // bit for bit the last frame (and not uniform)
  double mean_dn = 0.0;      // the grid's mean grey level, 0-255 (every channel alike)
  double contrast_dn = 0.0;  // ... and its standard deviation
};

class FrameFingerprint {
 public:
  // The frame's fingerprint replaces the last; repeats when they are the same and the
  // frame is not uniform. The brightness and contrast come from the same bytes.
  FrameLook Look(const cv::Mat& pixels);

 private:
  std::uint64_t last_ = 0;
  bool has_last_ = false;
};

}  // namespace boomerang::nav

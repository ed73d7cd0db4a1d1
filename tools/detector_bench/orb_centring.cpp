#include "tools/detector_bench/orb_centring.h"

#include <cmath>

namespace boomerang::tools::detector_bench {

std::vector<cv::KeyPoint> PixelCentredOrbKeypoints(const std::vector<cv::KeyPoint>& keypoints, cv::Size image_size,
                                                   double scale_factor) {
  std::vector<cv::KeyPoint> out = keypoints;
  for (cv::KeyPoint& k : out) {
    if (k.octave <= 0) continue;
    // The sizes of levels 0 .. octave, as ORB computes them.
    std::vector<double> w(static_cast<std::size_t>(k.octave) + 1), h(w.size());
    for (int l = 0; l <= k.octave; ++l) {
      const double s = std::pow(scale_factor, l);
      w[static_cast<std::size_t>(l)] = cvRound(image_size.width / s);
      h[static_cast<std::size_t>(l)] = cvRound(image_size.height / s);
    }
    // The pixel it was found at on its level (ORB multiplied it by f^octave in float).
    const double s = std::pow(scale_factor, k.octave);
    double x = std::round(k.pt.x / s), y = std::round(k.pt.y / s);
    for (int l = k.octave; l >= 1; --l) {
      const std::size_t i = static_cast<std::size_t>(l);
      x = (x + 0.5) * w[i - 1] / w[i] - 0.5;
      y = (y + 0.5) * h[i - 1] / h[i] - 0.5;
    }
    k.pt = cv::Point2f(static_cast<float>(x), static_cast<float>(y));
  }
  return out;
}

}  // namespace boomerang::tools::detector_bench

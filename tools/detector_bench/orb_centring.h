#pragma once
// Where OpenCV's ORB keypoints really are. ORB detects on a pyramid whose level l is the
// level l-1 resized to cvRound(size / f^l) (f = scaleFactor, 1.2), then reports a corner
// found at pixel x_l of level l at x_l * f^l in the full image. The centre of that pixel
// is elsewhere: (x_l + 0.5) * W_{l-1} / W_l - 0.5 in level l-1, and so on down to level
// 0 — up to 2-3 px away at the coarse levels of a 512 px frame. The exact ground truth of
// the benchmark shows it: under an exact 90-degree rotation ORB's level-0 points are
// found again with zero drift while its level-6 points all miss by more than 3 px; mapped
// by this function every level is found again exactly.
//
// The benchmark's ORB row is ORB as OpenCV returns it (what a user of OpenCV gets); this
// is for the known-answer test, for docs/detectors.md, and for whoever wants ORB's
// positions right (nav's feature detector uses ORB's multi-level points as they come).
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace boomerang::tools::detector_bench {

// `keypoints`: from cv::ORB (firstLevel 0) on an image of `image_size`, with
// `scale_factor` its scaleFactor. Returns them with pt at the level-0 position of the
// centre of the pixel each was found at; everything else unchanged.
std::vector<cv::KeyPoint> PixelCentredOrbKeypoints(const std::vector<cv::KeyPoint>& keypoints, cv::Size image_size,
                                                   double scale_factor = 1.2);

}  // namespace boomerang::tools::detector_bench

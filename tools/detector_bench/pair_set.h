#pragma once
// Image pairs with exact ground truth. Every pair is a reference frame and a changed one
// of the same ground, with the homography between their pixels known exactly: rendered
// nadir frames (the ideal pinhole: the renderer's lens distortion is off, as frames are
// after nav's undistortion) over a planar ground, so H = G_b G_a^-1 from the two camera
// poses (see homography.h), or the identity for a photometric change of one frame.
//
// Families (each against the same reference view, north-up at `altitude_m`):
//   rotation     the camera turned about its optical axis, 0-180 deg in 15 deg steps
//   scale        the altitude times 0.5, 0.71, 1.41, 2 (the ground scale: 1 / factor)
//   translation  the camera moved east, overlap of the footprints 90, 70, 50, 30 %
//   tilt         the camera pitched forward 10, 20, 30 deg (perspective)
//   blur         Gaussian (defocus) sigma 1 and 2 px, and 10 px of motion blur along track
//   brightness   brighter (+40), lower contrast (x0.5 +64), higher contrast (x1.5 -64)
//   noise        the renderer's sensor noise, sigma 2, 5, 10 grey levels
// The same families run on every world given, so the orthophoto and the generated world
// are compared like for like.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "render/renderer.h"
#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::tools::detector_bench {

struct BenchImage {
  std::string label;  // world/family/condition, for logs
  cv::Mat grey;       // CV_8UC1
};

struct ImagePair {
  std::string world;                   // the world's name ("generated", "autzen", or "external")
  std::string family;                  // one of FamilyNames(), or "external"
  std::string condition;               // human-readable level, e.g. "45 deg", "x2.00", "overlap 60 %"
  double value = 0.0;                  // the level as a number (deg, factor, %, px, grey levels)
  int a = 0;                           // index of the reference image in PairSet::images
  int b = 0;                           // index of the changed image
  cv::Matx33d H = cv::Matx33d::eye();  // pixels of a -> pixels of b, exact
};

struct PairSet {
  std::vector<BenchImage> images;
  std::vector<ImagePair> pairs;
};

// rotation, scale, translation, tilt, blur, brightness, noise.
inline const std::vector<std::string> kFamilyNames = {"rotation", "scale",      "translation", "tilt",
                                                      "blur",     "brightness", "noise"};

struct PairSetParams {
  // Reference view: over (centre_x_m, centre_y_m) of the world frame (ENU, m), at
  // altitude_m above the ground, north-up.
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double altitude_m = 300.0;
  // Families to render: any of kFamilyNames; empty = all.
  std::vector<std::string> families;
  // Levels per family (units in the names).
  std::vector<double> rotations_deg = {0, 15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180};
  std::vector<double> altitude_factors = {0.5, 0.71, 1.41, 2.0};
  std::vector<double> overlaps_pct = {90, 70, 50, 30};
  std::vector<double> tilts_deg = {10, 20, 30};
  std::vector<double> gaussian_sigmas_px = {1, 2};
  std::vector<double> motion_blur_px = {10};  // smear length in the image
  // (gain, offset): grey' = gain * grey + offset, saturated to 0-255.
  std::vector<std::pair<double, double>> gain_offsets = {{1.0, 40.0}, {0.5, 64.0}, {1.5, -64.0}};
  std::vector<double> noise_sigmas = {2, 5, 10};  // grey levels
  // Sub-frames of a motion-blurred frame, odd (the middle one is the pose).
  int motion_blur_samples = 9;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("centre_x_m", centre_x_m, "m", Range::Any());
    a->Visit("centre_y_m", centre_y_m, "m", Range::Any());
    a->Visit("altitude_m", altitude_m, "m", Range::Above(0, 5000));
    a->Choices("families", families, kFamilyNames);
    a->Visit("rotations_deg", rotations_deg, "deg", Range::Between(-360, 360));
    a->Visit("altitude_factors", altitude_factors, "", Range::Above(0, 10));
    a->Visit("overlaps_pct", overlaps_pct, "%", Range::Above(0, 100));
    a->Visit("tilts_deg", tilts_deg, "deg", Range::Between(0, 40));
    a->Visit("gaussian_sigmas_px", gaussian_sigmas_px, "px", Range::Above(0, 20));
    a->Visit("motion_blur_px", motion_blur_px, "px", Range::Above(0, 100));
    bool gains_ok = true;
    for (const auto& [gain, offset] : gain_offsets)
      gains_ok = gains_ok && gain > 0.0 && gain <= 16.0 && std::abs(offset) <= 255.0;
    a->Check(gains_ok, "gain_offsets", "gain must be in (0, 16], offset in [-255, 255]");
    a->Visit("noise_sigmas", noise_sigmas, "grey levels", Range::Above(0, 64));
    a->Visit("motion_blur_samples", motion_blur_samples, "", Range::Between(3, 63));
    a->Check(motion_blur_samples % 2 == 1, "motion_blur_samples", "must be odd");
  }
};

const std::vector<std::string>& FamilyNames();  // kFamilyNames

// The camera the pairs are rendered with: the IMX219 at 512 x 512 (the paper's size; as
// data/cameras/imx219_512x512.yaml), one grey channel, no distortion applied.
render::CameraParams BenchCameraParams(int width = 512, int height = 512);

// Renders every pair of `params` over the renderer's world and appends images and pairs
// to `out`, tagged with `world_name`. Noise seeds come from `rng`. Throws ParamError
// for params out of range or an unknown family.
void RenderPairs(render::Renderer& renderer, const std::string& world_name, const PairSetParams& params, Rng& rng,
                 PairSet& out);

// One external pair: two images (any format OpenCV reads, converted to grey) and H.
void AddExternalPair(const cv::Mat& a, const cv::Mat& b, const cv::Matx33d& H_ab, const std::string& label,
                     PairSet& out);

}  // namespace boomerang::tools::detector_bench

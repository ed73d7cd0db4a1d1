#include "tools/detector_bench/pair_set.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "render/renderer.h"
#include "render/world.h"

namespace boomerang::tools::detector_bench {
namespace {

// Normalised cross-correlation of a warped into b's frame by H, over the pixels a covers
// (a margin inside, where the warp's interpolation is clean).
double WarpedNcc(const cv::Mat& a, const cv::Mat& b, const cv::Matx33d& H) {
  cv::Mat warped, cover;
  cv::warpPerspective(a, warped, cv::Mat(H), b.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpPerspective(cv::Mat(a.size(), CV_8UC1, cv::Scalar(255)), cover, cv::Mat(H), b.size(), cv::INTER_NEAREST,
                      cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::erode(cover, cover, cv::Mat(), cv::Point(-1, -1), 4);
  cv::Mat wf, bf;
  warped.convertTo(wf, CV_64F);
  b.convertTo(bf, CV_64F);
  const cv::Scalar mw = cv::mean(wf, cover), mb = cv::mean(bf, cover);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (int y = 0; y < b.rows; ++y) {
    for (int x = 0; x < b.cols; ++x) {
      if (!cover.at<std::uint8_t>(y, x)) continue;
      const double u = wf.at<double>(y, x) - mw[0], v = bf.at<double>(y, x) - mb[0];
      sab += u * v;
      saa += u * u;
      sbb += v * v;
    }
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

TEST_CASE("Rendered pairs: every family, and each homography lines the frames up", "[rig][detector_bench][render]") {
  const render::CameraModel camera(BenchCameraParams());
  render::GeneratedWorldParams gw;
  render::Renderer renderer(camera, render::World::Generated(gw));
  PairSetParams p;
  p.rotations_deg = {0, 30, 90};
  p.altitude_factors = {1.41};
  p.overlaps_pct = {70};
  p.tilts_deg = {30};
  p.gaussian_sigmas_px = {2};
  p.motion_blur_px = {10};
  p.gain_offsets = {{1.5, -64.0}};
  p.noise_sigmas = {5};
  Rng rng = Rng::Stream(1, "test/noise");
  PairSet set;
  RenderPairs(renderer, "generated", p, rng, set);
  REQUIRE(set.pairs.size() == 10);
  CHECK(set.images.size() == 10);  // the reference serves rotation 0 too
  CHECK(set.images[0].grey.type() == CV_8UC1);
  CHECK(set.images[0].grey.size() == cv::Size(512, 512));
  std::vector<std::string> families;
  for (const ImagePair& pair : set.pairs) {
    if (families.empty() || families.back() != pair.family) families.push_back(pair.family);
    CHECK(pair.world == "generated");
    CHECK(pair.a == 0);
  }
  CHECK(families == FamilyNames());
  for (const ImagePair& pair : set.pairs) {
    const cv::Mat& a = set.images[static_cast<std::size_t>(pair.a)].grey;
    const cv::Mat& b = set.images[static_cast<std::size_t>(pair.b)].grey;
    const double ncc = WarpedNcc(a, b, pair.H);
    INFO(pair.family << " " << pair.condition << ": NCC " << ncc);
    if (pair.family == "blur" || pair.family == "noise") {
      CHECK(ncc > 0.8);
    } else {
      CHECK(ncc > 0.95);
    }
    // The same pair with H off by 4 px lines up far worse: the test can tell.
    if (pair.family == "rotation" || pair.family == "scale" || pair.family == "tilt") {
      const cv::Matx33d off = cv::Matx33d(1, 0, 4, 0, 1, 0, 0, 0, 1) * pair.H;
      CHECK(WarpedNcc(a, b, off) < ncc - 0.05);
    }
  }
  // Rotation by 90 deg about the centre of a square frame is an exact pixel permutation.
  const ImagePair& r90 = set.pairs[2];
  REQUIRE(r90.condition == "90 deg");
  cv::Mat rotated;
  cv::rotate(set.images[0].grey, rotated, cv::ROTATE_90_CLOCKWISE);
  const cv::Mat& b90 = set.images[static_cast<std::size_t>(r90.b)].grey;
  const bool clockwise = cv::norm(rotated, b90, cv::NORM_L1) < cv::norm(cv::Mat(rotated.t()), b90, cv::NORM_L1);
  cv::Mat expected;
  cv::rotate(set.images[0].grey, expected, clockwise ? cv::ROTATE_90_CLOCKWISE : cv::ROTATE_90_COUNTERCLOCKWISE);
  CHECK(cv::norm(expected, b90, cv::NORM_INF) <= 2.0);

  PairSetParams bad = p;
  bad.families = {"rotation", "zoom"};
  CHECK_THROWS_WITH(RenderPairs(renderer, "generated", bad, rng, set),
                    Catch::Contains("pairs.families: 'zoom' is not one of: rotation"));
}

}  // namespace boomerang::tools::detector_bench

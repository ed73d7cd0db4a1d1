#include "nav/vision/vision_frontend.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/nav/vision/test_cameras.h"

using namespace boomerang;
using namespace boomerang::nav;

using boomerang::nav::testing::Pinhole640;

namespace {
// A textured frame: random blobs, fixed seed.
msgs::Image Texture(double contrast) {
  cv::Mat noise(120, 160, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat big;
  cv::resize(noise, big, cv::Size(640, 480), 0, 0, cv::INTER_CUBIC);
  msgs::Image im;
  big.convertTo(im.pixels, CV_8UC1, contrast, 128.0 * (1.0 - contrast));
  im.t_sample = 42;
  return im;
}
}  // namespace

TEST_CASE("A level nadir frame projects to a ground footprint of height / focal length", "[nav][vision]") {
  VisionFrontend fe(Pinhole640());
  std::vector<GroundFeature> ground;
  const double h = 100.0;
  const Eigen::Vector3d p(50.0, -20.0, h);
  REQUIRE(fe.Process(Texture(1.0), Eigen::Quaterniond::Identity(), p, h, ground));
  REQUIRE(ground.size() > 100);
  // Yaw 0 (facing east): the image top is east, its right is south.
  for (const GroundFeature& f : ground) {
    const double east = (239.5 - f.pixel.y) * h / 529.62;
    const double north = -(f.pixel.x - 319.5) * h / 529.62;
    CHECK(f.p_W.x() == Approx(p.x() + east).margin(1e-6));
    CHECK(f.p_W.y() == Approx(p.y() + north).margin(1e-6));
  }
}

TEST_CASE("Below the least height nothing is projected", "[nav][vision]") {
  VisionFrontendParams params;
  params.min_height_m = 5.0;
  VisionFrontend fe(Pinhole640(), params);
  std::vector<GroundFeature> ground;
  CHECK_FALSE(fe.Process(Texture(1.0), Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 3), 3.0, ground));
  CHECK(ground.empty());
}

TEST_CASE("CLAHE finds corners on a washed-out frame", "[nav][vision]") {
  VisionFrontendParams with, without;
  without.clahe_clip_limit = 0.0;
  with.detector.fast_threshold = without.detector.fast_threshold = 20;
  VisionFrontend a(Pinhole640(), with), b(Pinhole640(), without);
  const msgs::Image flat = Texture(0.08);
  a.Prepare(flat);
  b.Prepare(flat);
  const std::size_t n_with = a.Detect().keypoints.size();
  const std::size_t n_without = b.Detect().keypoints.size();
  INFO(n_with << " with CLAHE, " << n_without << " without");
  CHECK(n_with > 4 * std::max<std::size_t>(n_without, 10));
}

TEST_CASE("A gimbal-level camera ignores the body tilt", "[nav][vision]") {
  VisionFrontendParams params;
  params.gimbal_level = true;
  VisionFrontend level(Pinhole640(), params);
  std::vector<GroundFeature> tilted, flat;
  const Eigen::Quaterniond q_tilted(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d p(0, 0, 80);
  REQUIRE(level.Process(Texture(1.0), q_tilted, p, 80.0, tilted));
  REQUIRE(level.Project(Eigen::Quaterniond::Identity(), p, 80.0, flat));
  REQUIRE(tilted.size() == flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) CHECK((tilted[i].p_W - flat[i].p_W).norm() < 1e-9);
}

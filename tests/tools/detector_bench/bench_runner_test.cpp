#include "tools/detector_bench/bench_runner.h"

#include <catch2/catch.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "render/renderer.h"
#include "render/scene.h"
#include "render/world.h"
#include "tools/detector_bench/orb_centring.h"

namespace boomerang::tools::detector_bench {
namespace {

// One rendered nadir frame of the generated world, 512 x 512, north-up from 300 m.
cv::Mat RenderedFrame() {
  const render::CameraModel camera(BenchCameraParams());
  render::Renderer renderer(camera, render::World::Generated(render::GeneratedWorldParams{}));
  render::Scene scene;
  scene.X_WC.push_back(camera.CameraPose(render::PoseFromXyzRpy(0, 0, 300, 0, 0, 1.5707963)));
  scene.distortion = false;
  return renderer.Render(scene);
}

}  // namespace

TEST_CASE("Known answer: a frame and its exact 90-degree rotation, ORB and FAST tracked >= 95 %, drift <= 0.5 px",
          "[rig][detector_bench][render]") {
  cv::setNumThreads(1);
  const cv::Mat a = RenderedFrame();
  REQUIRE(a.type() == CV_8UC1);
  cv::Mat b;
  cv::rotate(a, b, cv::ROTATE_90_CLOCKWISE);
  // Clockwise: (x, y) -> (rows - 1 - y, x).
  const cv::Matx33d H(0, -1, a.rows - 1.0, 1, 0, 0, 0, 0, 1);
  PairSet set;
  AddExternalPair(a, b, H, "rot90", set);
  const std::vector<DetectorResults> r = RunBench(set, {"FAST", "ORB"}, BenchParams{}, nullptr);
  REQUIRE(r.size() == 2);
  for (const DetectorResults& d : r) {
    REQUIRE(d.available);
    REQUIRE(d.pairs.size() == 1);
    const PairMetrics& m = d.pairs[0];
    INFO(d.name << ": " << m.keypoints_a << " / " << m.keypoints_b << " keypoints, " << m.tracking.found << " of "
                << m.tracking.eligible << " found, drift " << m.tracking.MeanDriftPx() << " px, repeatability "
                << m.repeatability_pct << " %, corner error " << m.homography.corner_error_px << " px");
    CHECK(m.keypoints_a >= 400);
    CHECK(m.tracking.eligible >= 400);
    CHECK(m.repeatability_pct >= 95.0);
    CHECK(m.matching.ScorePercent() >= 80.0);
    CHECK(m.homography.CorrectAt(1.0));
    CHECK(d.images[0].wall_ms.size() == 1);
    if (d.name == "FAST") {
      CHECK(m.tracking.TrackedPercent() >= 95.0);
      CHECK(m.tracking.MeanDriftPx() <= 0.5);
    }
  }

  // ORB: its pyramid levels put a keypoint at x_l * 1.2^l, not at the centre of the
  // level's pixel (orb_centring.h). Level 0 is exact as it comes; at the pixel centres,
  // every level is.
  std::vector<cv::KeyPoint> ka, kb;
  cv::ORB::create()->detect(a, ka);
  cv::ORB::create()->detect(b, kb);
  std::vector<cv::KeyPoint> a0, b0;
  for (const cv::KeyPoint& k : ka) {
    if (k.octave == 0) a0.push_back(k);
  }
  for (const cv::KeyPoint& k : kb) {
    if (k.octave == 0) b0.push_back(k);
  }
  REQUIRE(a0.size() >= 50);
  const TrackingResult level0 = TrackFeatures(a0, b0, H, b.size());
  CHECK(level0.TrackedPercent() >= 99.0);
  CHECK(level0.MeanDriftPx() <= 0.01);
  const TrackingResult centred =
      TrackFeatures(PixelCentredOrbKeypoints(ka, a.size()), PixelCentredOrbKeypoints(kb, b.size()), H, b.size());
  INFO("ORB at pixel centres: " << centred.found << " of " << centred.eligible << ", drift " << centred.MeanDriftPx());
  CHECK(centred.eligible >= 400);
  CHECK(centred.TrackedPercent() >= 95.0);
  CHECK(centred.MeanDriftPx() <= 0.5);
  const TrackingResult raw = TrackFeatures(ka, kb, H, b.size());
  CHECK(raw.MeanDriftPx() > centred.MeanDriftPx());

  // The metrics notice a wrong ground truth: the same pair with H off by 5 px. (Not by
  // FAST's tracked %: at its density chance alone finds most predictions; its chance
  // rate says so.)
  PairSet wrong;
  AddExternalPair(a, b, cv::Matx33d(1, 0, 5, 0, 1, 0, 0, 0, 1) * H, "rot90 off by 5 px", wrong);
  const std::vector<DetectorResults> w = RunBench(wrong, {"FAST", "ORB"}, BenchParams{}, nullptr);
  CHECK_FALSE(w[0].pairs[0].homography.CorrectAt(3.0));
  CHECK(w[0].pairs[0].tracking.chance_pct > 40.0);
  CHECK(w[1].pairs[0].tracking.TrackedPercent() < 30.0);
  CHECK(w[1].pairs[0].tracking.chance_pct < 10.0);

  // Deterministic: a second run gives the same counts, tracks and drifts.
  const std::vector<DetectorResults> again = RunBench(set, {"FAST", "ORB"}, BenchParams{}, nullptr);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const PairMetrics &x = r[i].pairs[0], &y = again[i].pairs[0];
    CHECK(x.keypoints_a == y.keypoints_a);
    CHECK(x.tracking.found == y.tracking.found);
    CHECK(x.tracking.drift_sum_px == y.tracking.drift_sum_px);
    CHECK(x.correspondences == y.correspondences);
    CHECK(x.matching.correct == y.matching.correct);
    CHECK(x.homography.corner_error_px == y.homography.corner_error_px);
  }
}

TEST_CASE("An unavailable detector stays in the results, with its reason", "[rig][detector_bench]") {
  cv::Mat img(128, 128, CV_8UC1, cv::Scalar(100));
  cv::circle(img, {64, 64}, 10, cv::Scalar(200), cv::FILLED);
  PairSet set;
  AddExternalPair(img, img, cv::Matx33d::eye(), "same", set);
  const std::vector<DetectorResults> r = RunBench(set, {"SURF", "STAR"}, BenchParams{}, nullptr);
  REQUIRE(r.size() == 2);
  CHECK(r[0].name == "SURF");
  if (!r[0].available) {
    CHECK(r[0].unavailable.rfind("unavailable in this OpenCV build", 0) == 0);
    CHECK(r[0].pairs.empty());
  }
  CHECK(r[1].available);
  REQUIRE(r[1].pairs.size() == 1);
  CHECK(r[1].pairs[0].keypoints_a >= 1);
  CHECK(r[1].pairs[0].tracking.TrackedPercent() == Approx(100.0));
  BenchParams bad;
  bad.time_repeats = 0;
  CHECK_THROWS_AS(RunBench(set, {"STAR"}, bad, nullptr), boomerang::ParamError);
}

}  // namespace boomerang::tools::detector_bench

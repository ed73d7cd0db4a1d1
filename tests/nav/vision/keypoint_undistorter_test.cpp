#include "nav/vision/keypoint_undistorter.h"

#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "nav/vision/camera_intrinsics_cv.h"
#include "nav/vision/vision_frontend.h"
#include "tests/nav/vision/test_cameras.h"

using namespace boomerang;
using namespace boomerang::nav;

using boomerang::nav::testing::Barrel640;

namespace {

// Undistorted pixel -> raw pixel through the Brown-Conrady model (cv::projectPoints).
cv::Point2f Distort(const CameraIntrinsics& k, cv::Point2f u) {
  const cv::Point3f ray((u.x - k.cx()) / k.fx(), (u.y - k.cy()) / k.fy(), 1.0f);
  std::vector<cv::Point2f> out;
  cv::projectPoints(std::vector<cv::Point3f>{ray}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(CvCameraMatrix(k)),
                    cv::Mat(CvDistortion(k)), out);
  return out[0];
}

// A textured pinhole frame, then the same scene as the barrelled lens sees it.
cv::Mat PinholeTexture() {
  cv::Mat noise(120, 160, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat big;
  cv::resize(noise, big, cv::Size(960, 720), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(160, 120, 640, 480)).clone();
}
cv::Mat Barrelled(const CameraIntrinsics& k, const cv::Mat& pinhole) {
  // Each raw pixel samples the pinhole frame where its ray lands.
  std::vector<cv::Point2f> raw, und;
  for (int y = 0; y < pinhole.rows; ++y) {
    for (int x = 0; x < pinhole.cols; ++x) raw.emplace_back(x, y);
  }
  cv::undistortPoints(raw, und, cv::Mat(CvCameraMatrix(k)), cv::Mat(CvDistortion(k)), cv::noArray(),
                      cv::Mat(CvCameraMatrix(k)), cv::TermCriteria(cv::TermCriteria::COUNT, 50, 0));
  cv::Mat map(pinhole.size(), CV_32FC2, und.data());
  cv::Mat out;
  cv::remap(pinhole, out, map, cv::Mat(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}
}  // namespace

TEST_CASE("Keypoint undistortion inverts the lens model to a thousandth of a pixel", "[nav][vision]") {
  const CameraIntrinsics k = Barrel640();
  KeypointUndistorter u(k, CvCameraMatrix(k), FeatureDetector::kBorderPx);
  std::vector<cv::Point2f> truth, raw, back;
  for (float y = 40.0f; y <= 440.0f; y += 50.0f) {
    for (float x = 40.0f; x <= 600.0f; x += 70.0f) {
      truth.emplace_back(x, y);
      raw.push_back(Distort(k, {x, y}));
    }
  }
  u.Undistort(raw, back);
  REQUIRE(back.size() == truth.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) worst = std::max(worst, double(cv::norm(back[i] - truth[i])));
  INFO("worst error " << worst << " px");
  CHECK(worst < 1e-3);
  // The corner moves by pixels: the test would see a missing undistortion.
  CHECK(cv::norm(raw.front() - truth.front()) > 5.0);
}

TEST_CASE("The detection mask is the undistorted frame's field of view less the margin", "[nav][vision]") {
  const CameraIntrinsics k = Barrel640();
  const int margin = FeatureDetector::kBorderPx;
  KeypointUndistorter u(k, CvCameraMatrix(k), margin);
  const cv::Mat& m = u.mask();
  REQUIRE(m.size() == CvImageSize(k));
  REQUIRE(m.type() == CV_8UC1);
  CHECK(m.at<std::uint8_t>(240, 320) == 255);
  // A barrel squeezes the edge: the raw corner is outside the pinhole frame (same K).
  CHECK(m.at<std::uint8_t>(0, 0) == 0);
  // Just inside and just outside the margin of the undistorted frame, through the lens.
  const cv::Point2f in = Distort(k, {margin + 2.0f, 240.0f});
  const cv::Point2f out = Distort(k, {margin - 2.0f, 240.0f});
  CHECK(m.at<std::uint8_t>(cvRound(in.y), cvRound(in.x)) == 255);
  CHECK(m.at<std::uint8_t>(cvRound(out.y), cvRound(out.x)) == 0);
}

TEST_CASE("Detecting on the raw frame finds the corners an undistorted frame shows, in its coordinates",
          "[nav][vision]") {
  const CameraIntrinsics k = Barrel640();
  const cv::Mat pinhole = PinholeTexture();
  msgs::Image raw;
  raw.pixels = Barrelled(k, pinhole);
  VisionFrontendParams by_keypoints, by_frame;
  by_frame.undistort_mode = UndistortMode::kFrame;
  VisionFrontend a(k, by_keypoints), b(k, by_frame);
  std::vector<GroundFeature> fa, fb;
  const Eigen::Vector3d p(0, 0, 100);
  REQUIRE(a.Process(raw, Eigen::Quaterniond::Identity(), p, 100.0, fa));
  REQUIRE(b.Process(raw, Eigen::Quaterniond::Identity(), p, 100.0, fb));
  REQUIRE(fa.size() > 100);
  REQUIRE(fb.size() > 100);
  // Both modes keep the strongest points of slightly different candidates (the remap
  // resamples the frame), so they share only some. Away from the centre, where the lens
  // moves a point by over 2 px, a shared corner lands on the same undistorted pixel, and
  // so the same ground point, only if the keypoint is undistorted right; by chance, 1 in
  // ~300.
  int outer = 0, shared = 0;
  for (const GroundFeature& f : fa) {
    if (cv::norm(f.pixel - cv::Point2f(319.5f, 239.5f)) < 150.0) continue;
    ++outer;
    for (const GroundFeature& g : fb) {
      if (cv::norm(f.pixel - g.pixel) < 1.0) {
        ++shared;
        CHECK((f.p_W - g.p_W).norm() < 0.25);
        break;
      }
    }
  }
  INFO(shared << " of " << outer << " outer keypoint-mode corners within 1 px of a frame-mode one");
  REQUIRE(outer > 50);
  CHECK(shared > outer / 5);
  // And none lies outside the undistorted frame's field of view.
  for (const GroundFeature& f : fa) {
    CHECK(f.pixel.x >= FeatureDetector::kBorderPx - 0.5f);
    CHECK(f.pixel.x < 640 - FeatureDetector::kBorderPx + 0.5f);
  }
}

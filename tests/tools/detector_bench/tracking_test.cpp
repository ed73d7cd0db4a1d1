#include "tools/detector_bench/tracking.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace boomerang::tools::detector_bench {

TEST_CASE("Tracking: found within epsilon at the predicted position, drift, eligibility", "[rig][detector_bench]") {
  const cv::Size size(512, 512);
  const cv::Matx33d shift(1, 0, 10, 0, 1, -5, 0, 0, 1);  // a -> b: 10 px right, 5 up
  std::vector<cv::KeyPoint> a, b;
  for (int i = 0; i < 10; ++i) {
    a.emplace_back(50.0f + 40.0f * i, 200.0f, 7.0f);
    // Predicted (60 + 40 i, 195); b has them 0, 1, 2 ... px off along y: within 3 px, four.
    b.emplace_back(60.0f + 40.0f * i, 195.0f + static_cast<float>(i), 7.0f);
  }
  const TrackingResult r = TrackFeatures(a, b, shift, size);
  CHECK(r.eligible == 10);
  CHECK(r.found == 4);  // offsets 0, 1, 2, 3 px (3 is within epsilon = 3)
  CHECK(r.TrackedPercent() == Approx(40.0));
  CHECK(r.MeanDriftPx() == Approx((0.0 + 1.0 + 2.0 + 3.0) / 4.0));
  CHECK(r.matches.size() == 4);

  // Points predicted outside the second image (with their region) are not eligible.
  const std::vector<cv::KeyPoint> edge = {cv::KeyPoint(499, 100, 7), cv::KeyPoint(505, 100, 7)};
  const TrackingResult e = TrackFeatures(edge, {}, shift, size);
  CHECK(e.eligible == 0);  // 509 + 3.5 and 515 + 3.5 are beyond 511.5
  CHECK(e.found == 0);
  CHECK(std::isnan(e.MeanDriftPx()));

  // One to one: two predictions near one point, one found (the closer).
  const std::vector<cv::KeyPoint> pair = {cv::KeyPoint(100, 100, 7), cv::KeyPoint(101.5f, 100, 7)};
  const std::vector<cv::KeyPoint> single = {cv::KeyPoint(111.2f, 95, 7)};
  const TrackingResult o = TrackFeatures(pair, single, shift, size);
  CHECK(o.eligible == 2);
  CHECK(o.found == 1);
  REQUIRE(o.matches.size() == 1);
  CHECK(o.matches[0].first == 1);
  CHECK(o.MeanDriftPx() == Approx(0.3).margin(1e-5));

  TrackingParams bad;
  bad.epsilon_px = 0.0;
  CHECK_THROWS_AS(TrackFeatures(a, b, shift, size, bad), boomerang::ParamError);
}

}  // namespace boomerang::tools::detector_bench

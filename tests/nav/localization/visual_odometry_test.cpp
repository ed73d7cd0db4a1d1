#include "nav/localization/visual_odometry.h"

#include <catch2/catch.hpp>

#include "tests/nav/localization/synthetic_features.h"

using namespace boomerang::nav;
using boomerang::msgs::FromSeconds;

TEST_CASE("Odometry measures the mean velocity over the keyframe interval", "[nav][localization]") {
  // The ground seen at the keyframe and again 0.5 s later. The estimate moved the body
  // by 5.0 m east; truly it moved 5.4 m east and 0.3 m north, so the second frame,
  // projected with the estimate, is misplaced by (-0.4, -0.3).
  const auto ground = test::ScatteredFeatures(300, {50.0, 20.0}, 100.0, 21);
  VisualOdometry vo;
  const Eigen::Vector2d p_kf(50.0, 20.0);
  vo.SetKeyframe(ground, p_kf, FromSeconds(10.0));
  CHECK_FALSE(vo.Due(FromSeconds(10.4)));
  REQUIRE(vo.Due(FromSeconds(10.5)));
  const Eigen::Vector2d p_est = p_kf + Eigen::Vector2d(5.0, 0.0);
  const auto frame = test::Misplaced(ground, p_est, 0.0, {-0.4, -0.3});
  const VelocityFix v = vo.Track(frame, p_est, FromSeconds(10.5));
  REQUIRE(v.accepted);
  CHECK(v.v_W.x() == Approx(5.4 / 0.5).margin(1e-3));
  CHECK(v.v_W.y() == Approx(0.3 / 0.5).margin(1e-3));
  CHECK(v.t_mid == FromSeconds(10.25));
  CHECK(v.cov(0, 0) > 0.0);
}

TEST_CASE("Odometry without a keyframe measures nothing", "[nav][localization]") {
  VisualOdometry vo;
  CHECK_FALSE(vo.Due(FromSeconds(100.0)));
  CHECK_FALSE(vo.Track(test::ScatteredFeatures(50, {0.0, 0.0}, 50.0, 22), {0.0, 0.0}, FromSeconds(1.0)).accepted);
  CHECK_THROWS_AS(VisualOdometry(VisualOdometryParams{.keyframe_interval_s = 0.0}), boomerang::ParamError);
}

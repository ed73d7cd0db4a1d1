#include "render/scene.h"

#include <catch2/catch.hpp>

using namespace boomerang::render;

TEST_CASE("PoseFromXyzRpy is Z-Y-X (yaw turns x toward y)", "[render][scene]") {
  const Eigen::Isometry3d X = PoseFromXyzRpy(1, 2, 3, 0, 0, M_PI / 2);
  CHECK((X.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  CHECK((X.translation() - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
  const Eigen::Isometry3d P = PoseFromXyzRpy(0, 0, 0, 0, 0.3, 0);  // nose down: x tips toward -z
  CHECK((P.linear() * Eigen::Vector3d::UnitX()).z() < 0);
}

TEST_CASE("A sharp frame has one pose and draws one noise seed", "[render][scene]") {
  const CameraModel cam{CameraParams{}};
  BodyState body;
  body.X_WB = PoseFromXyzRpy(5, 6, 40, 0, 0, 1);
  boomerang::Rng rng = boomerang::Rng::Stream(7, "cam");
  boomerang::Rng copy = rng;
  const Scene s = MakeScene(cam, body, rng);
  REQUIRE(s.X_WC.size() == 1);
  CHECK(s.noise_seed == copy.NextU64());
  CHECK(rng.NextU64() == copy.NextU64());  // exactly one draw
  CHECK(s.X_WC[0].isApprox(cam.CameraPose(body.X_WB)));
  CHECK(s.contrast == 1.0);
}

TEST_CASE("The scene carries the camera's gain and contrast", "[render][scene]") {
  CameraParams p;
  p.exposure_gain = 1.5;
  p.contrast = 2.5;
  const CameraModel cam(p);
  boomerang::Rng rng(2);
  const Scene s = MakeScene(cam, BodyState{}, rng);
  CHECK(s.gain == 1.5);
  CHECK(s.contrast == 2.5);
}

TEST_CASE("Motion blur spreads sub-poses over the exposure, centred on t_sample", "[render][scene]") {
  CameraParams p;
  p.exposure_time_s = 0.01;
  p.blur_samples = 5;
  const CameraModel cam(p);
  BodyState body;
  body.X_WB = PoseFromXyzRpy(0, 0, 40, 0, 0, 0);
  body.v_WB = Eigen::Vector3d(10, 0, 0);
  body.w_WB_B = Eigen::Vector3d(0, 0, 2.0);
  boomerang::Rng rng(1);
  const Scene s = MakeScene(cam, body, rng);
  REQUIRE(s.X_WC.size() == 5);
  CHECK(s.X_WC[2].isApprox(cam.CameraPose(body.X_WB)));  // the middle sample is t_sample
  CHECK(s.X_WC[4].translation().x() - s.X_WC[0].translation().x() == Approx(10.0 * 0.01 * 0.8));
  CHECK(s.X_WC[0].translation().x() == Approx(-s.X_WC[4].translation().x()));
}

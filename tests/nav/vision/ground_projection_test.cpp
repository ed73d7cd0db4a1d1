#include "nav/vision/ground_projection.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <opencv2/calib3d.hpp>

namespace boomerang::nav {
namespace {

CameraIntrinsics Pinhole() {
  CameraIntrinsics k;
  SetImageSize(k, cv::Size(640, 480));
  SetCameraMatrix(k, cv::Matx33d(500.0, 0.0, 321.5, 0.0, 510.0, 238.25, 0.0, 0.0, 1.0));
  return k;
}

Eigen::Quaterniond Attitude(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Written out here, not taken from the class: top of the image forward, right of the
// image the body's right (-y_B), looking down.
Eigen::Matrix3d NadirR_BC() {
  Eigen::Matrix3d r;
  r << 0, -1, 0,  //
      -1, 0, 0,   //
      0, 0, -1;
  return r;
}

struct Lcg {
  std::uint32_t s;
  double Uniform(double lo, double hi) {
    s = s * 1664525u + 1013904223u;
    return lo + (hi - lo) * (s >> 8) / 16777216.0;
  }
};

}  // namespace

TEST_CASE("GroundProjector mount matches the renderer's nadir convention", "[nav][vision][ground]") {
  CHECK(GroundProjector::R_BC().isApprox(NadirR_BC(), 0.0));
  CHECK(GroundProjector::R_BC().determinant() == Approx(1.0));
}

TEST_CASE("A level nadir camera gives the paper's L = offset * height / focal", "[nav][vision][ground]") {
  const CameraIntrinsics k = Pinhole();
  const GroundProjector projector(k);
  const Eigen::Vector3d p_WB(10.0, 20.0, 100.0);
  for (double h : {3.0, 50.0, 117.3}) {
    for (const cv::Point2f px :
         {cv::Point2f(400.0f, 200.0f), cv::Point2f(5.0f, 470.0f), cv::Point2f(321.5f, 238.25f)}) {
      const double du = px.x - k.cx(), dv = px.y - k.cy();
      // Heading east (yaw 0): image up is east (+x), image right is south (-y).
      const auto g = projector.Project(px, Eigen::Quaterniond::Identity(), p_WB, h);
      REQUIRE(g);
      CHECK(g->x() == Approx(p_WB.x() - dv * h / k.fy()).margin(1e-9));
      CHECK(g->y() == Approx(p_WB.y() - du * h / k.fx()).margin(1e-9));
      CHECK(g->z() == Approx(p_WB.z() - h));
      // Heading north (yaw 90 deg): image up is north, image right is east.
      const auto n = projector.Project(px, Attitude(0, 0, M_PI / 2), p_WB, h);
      REQUIRE(n);
      CHECK(n->x() == Approx(p_WB.x() + du * h / k.fx()).margin(1e-9));
      CHECK(n->y() == Approx(p_WB.y() - dv * h / k.fy()).margin(1e-9));
    }
  }
}

TEST_CASE("A tilted camera matches a brute-force ray-plane intersection", "[nav][vision][ground]") {
  const CameraIntrinsics k = Pinhole();
  GroundProjectorParams params;
  params.p_BC = {0.05, -0.02, -0.03};
  const GroundProjector projector(k, params);
  Lcg rng{7};
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = Attitude(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(-3.2, 3.2));
    const Eigen::Vector3d p_WB(rng.Uniform(-500, 500), rng.Uniform(-500, 500), rng.Uniform(-5, 150));
    const double h = rng.Uniform(5.0, 150.0);
    const cv::Point2f px(static_cast<float>(rng.Uniform(0, 640)), static_cast<float>(rng.Uniform(0, 480)));
    const auto g = projector.Project(px, q, p_WB, h);
    // Brute force: march the ray by bisection until it reaches the ground plane.
    const Eigen::Matrix3d R_WB = q.toRotationMatrix();
    const Eigen::Vector3d p_WC = p_WB + R_WB * params.p_BC;
    const Eigen::Vector3d ray_C((px.x - k.cx()) / k.fx(), (px.y - k.cy()) / k.fy(), 1.0);
    const Eigen::Vector3d d_W = R_WB * NadirR_BC() * ray_C.normalized();
    const double ground_z = p_WC.z() - h;
    if (d_W.z() >= 0.0) {
      CHECK_FALSE(g);
      continue;
    }
    REQUIRE(g);
    double lo = 0.0, hi = 1e7;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (p_WC.z() + mid * d_W.z() > ground_z ? lo : hi) = mid;
    }
    const Eigen::Vector3d expected = p_WC + lo * d_W;
    CHECK((*g - expected).norm() < 1e-6 * std::max(1.0, lo));
    ++hits;
  }
  CHECK(hits > 150);
}

TEST_CASE("GroundProjector undoes lens distortion", "[nav][vision][ground]") {
  CameraIntrinsics k = Pinhole();
  SetDistortion(k, cv::Vec<double, 5>(-0.28, 0.09, 0.0007, -0.0004, -0.012));
  const GroundProjector projector(k);
  const Eigen::Quaterniond q = Attitude(0.1, -0.15, 0.7);
  const Eigen::Vector3d p_WB(3.0, -4.0, 80.0);
  const double h = 80.0;
  const Eigen::Matrix3d R_WC = q.toRotationMatrix() * NadirR_BC();
  // Ground points seen by the camera, to distorted pixels with OpenCV's own projection.
  const Eigen::Matrix3d R_CW = R_WC.transpose();
  cv::Matx33d r_cw;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) r_cw(a, b) = R_CW(a, b);
  }
  const Eigen::Vector3d t = -R_CW * p_WB;
  cv::Vec3d rvec;
  cv::Rodrigues(r_cw, rvec);
  std::vector<cv::Point3d> world;
  for (double x = -40; x <= 40; x += 20) {
    for (double y = -30; y <= 30; y += 15) world.emplace_back(p_WB.x() + x, p_WB.y() + y, 0.0);
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(world, rvec, cv::Vec3d(t.x(), t.y(), t.z()), cv::Mat(CvCameraMatrix(k)), cv::Mat(CvDistortion(k)),
                    pixels);
  std::vector<cv::Point2f> px(pixels.begin(), pixels.end());
  std::vector<std::optional<Eigen::Vector3d>> ground;
  projector.ProjectAll(px, q, p_WB, h, ground);
  REQUIRE(ground.size() == world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    REQUIRE(ground[i]);
    // Pixels pass through float: about 1e-5 px, i.e. well under a millimetre at 80 m.
    CHECK(ground[i]->x() == Approx(world[i].x).margin(1e-3));
    CHECK(ground[i]->y() == Approx(world[i].y).margin(1e-3));
  }
}

TEST_CASE("Rays at or above the horizon give no ground point", "[nav][vision][ground]") {
  const CameraIntrinsics k = Pinhole();
  const GroundProjector projector(k);
  const cv::Point2f centre(static_cast<float>(k.cx()), static_cast<float>(k.cy()));
  const Eigen::Vector3d p(0, 0, 50);
  CHECK_FALSE(projector.Project(centre, Attitude(100.0 * M_PI / 180.0, 0, 0), p, 50.0));
  CHECK_FALSE(projector.Project(centre, Attitude(0, M_PI / 2, 0), p, 50.0));  // looking at the horizon
  CHECK(projector.Project(centre, Attitude(0, 80.0 * M_PI / 180.0, 0), p, 50.0));
  CHECK_FALSE(projector.Project(centre, Eigen::Quaterniond::Identity(), p, 0.0));
  CHECK_FALSE(projector.Project(centre, Eigen::Quaterniond::Identity(), p, -2.0));

  GroundProjectorParams params;
  params.min_depression_rad = 20.0 * M_PI / 180.0;
  const GroundProjector strict(k, params);
  // Pitched 75 deg: the optical axis is 15 deg below the horizon, under the 20 deg floor.
  CHECK_FALSE(strict.Project(centre, Attitude(0, 75.0 * M_PI / 180.0, 0), p, 50.0));
  CHECK(strict.Project(centre, Attitude(0, 65.0 * M_PI / 180.0, 0), p, 50.0));
  params.min_depression_rad = 2.0;
  CHECK_THROWS_AS(GroundProjector(k, params), boomerang::ParamError);
}

}  // namespace boomerang::nav

#include "render/camera_model.h"

#include <catch2/catch.hpp>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "render/input_error.h"
#include "render/scene.h"

using boomerang::render::CameraModel;
using boomerang::render::CameraParams;
using boomerang::render::InputError;

TEST_CASE("IMX219 binned to 640x480 keeps the full width", "[render][camera]") {
  const CameraModel cam{CameraParams{}};
  CHECK(cam.binning() == Approx(5.125));
  CHECK(cam.fx() == Approx(3.04e-3 / (1.12e-6 * 5.125)).epsilon(1e-12));
  CHECK(cam.fx() == Approx(529.617).margin(0.001));
  CHECK(cam.fy() == cam.fx());
  CHECK(cam.cx() == 319.5);
  CHECK(cam.cy() == 239.5);
}

TEST_CASE("IMX219 at 512x512 crops the central square of the sensor", "[render][camera]") {
  CameraParams p;
  p.width = 512;
  p.height = 512;
  const CameraModel cam(p);
  CHECK(cam.binning() == Approx(2464.0 / 512.0));
  CHECK(cam.fx() == Approx(564.0).margin(0.01));
  CHECK(cam.cx() == 255.5);
}

TEST_CASE("Non-integer binning uses the limiting axis", "[render][camera]") {
  CameraParams p;
  p.width = 1000;
  p.height = 800;  // 3280/1000 = 3.28, 2464/800 = 3.08: height limits
  const CameraModel cam(p);
  CHECK(cam.binning() == Approx(3.08));
}

TEST_CASE("Calibrated intrinsics override the optics", "[render][camera]") {
  CameraParams p;
  p.fx = 500.0;
  p.fy = 502.0;
  p.cx = 321.0;
  p.cy = 0.0;
  const CameraModel cam(p);
  CHECK(cam.fx() == 500.0);
  CHECK(cam.fy() == 502.0);
  CHECK(cam.cx() == 321.0);
  CHECK(cam.cy() == 0.0);
}

TEST_CASE("An image size of 0 is an input error", "[render][camera]") {
  CameraParams p;
  p.width = 0;
  CHECK_THROWS_AS(CameraModel(p), boomerang::ParamError);
  p.width = 640;
  p.height = 9000;
  CHECK_THROWS_AS(CameraModel(p), boomerang::ParamError);
  p.height = 480;
  p.focal_length_mm = 0.0;
  CHECK_THROWS_AS(CameraModel(p), boomerang::ParamError);
}

TEST_CASE("A contrast of 0, 5 or NaN (outside 0 < c <= 4) is rejected, naming the field", "[render][camera]") {
  auto error_of = [](double contrast) -> std::string {
    CameraParams p;
    p.contrast = contrast;
    try {
      CameraModel{p};
    } catch (const boomerang::ParamError& e) {
      return e.what();
    }
    return "";
  };
  for (double bad : {0.0, -1.0, 5.0, std::numeric_limits<double>::quiet_NaN()}) {
    INFO(bad);
    const std::string e = error_of(bad);
    CHECK(e.find("camera.contrast = ") == 0);
    CHECK(e.find("must be in (0, 4]") != std::string::npos);
  }
  CHECK(error_of(4.0).empty());
  CHECK(error_of(0.25).empty());
  CHECK(CameraParams{}.contrast == 1.0);
}

TEST_CASE("Projection matches cv::projectPoints with distortion", "[render][camera]") {
  const CameraModel cam{CameraParams{}};
  std::vector<cv::Point3d> pts;
  for (double x = -0.6; x <= 0.6; x += 0.15) {
    for (double y = -0.45; y <= 0.45; y += 0.15) pts.emplace_back(x * 10.0, y * 10.0, 10.0 + x);
  }
  std::vector<cv::Point2d> cv_px;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(cam.CameraMatrix()), cam.DistCoeffs(), cv_px);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto px = cam.ProjectCamera(Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z));
    REQUIRE(px);
    CHECK(px->x() == Approx(cv_px[i].x).margin(1e-9));
    CHECK(px->y() == Approx(cv_px[i].y).margin(1e-9));
  }
  CHECK_FALSE(cam.ProjectCamera(Eigen::Vector3d(0, 0, -1)));
}

TEST_CASE("Undistort inverts Distort over the whole image", "[render][camera]") {
  const CameraModel cam{CameraParams{}};
  double worst = 0.0;
  for (int v = 0; v < cam.height(); v += 7) {
    for (int u = 0; u < cam.width(); u += 7) {
      const auto ray = cam.PixelToRay(Eigen::Vector2d(u, v));
      REQUIRE(ray);
      const auto px = cam.ProjectCamera(Eigen::Vector3d(ray->x(), ray->y(), 1.0));
      worst = std::max(worst, (*px - Eigen::Vector2d(u, v)).norm());
    }
  }
  CHECK(worst < 1e-9);
  // The default lens is a barrel: the corner ray is wider than the pinhole's.
  const auto corner = cam.PixelToRay(Eigen::Vector2d(0, 0));
  CHECK(std::abs(corner->x()) > std::abs((0 - cam.cx()) / cam.fx()));
}

TEST_CASE("The ray table holds each pixel's ray", "[render][camera]") {
  const CameraModel cam{CameraParams{}};
  const cv::Mat rays = cam.RayTable(true);
  REQUIRE(rays.type() == CV_32FC2);
  REQUIRE(rays.rows == 480);
  REQUIRE(rays.cols == 640);
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{0, 0}, {639, 479}, {320, 100}}) {
    const auto ray = cam.PixelToRay(Eigen::Vector2d(u, v));
    CHECK(rays.at<cv::Vec2f>(v, u)[0] == Approx(ray->x()).margin(1e-6));
    CHECK(rays.at<cv::Vec2f>(v, u)[1] == Approx(ray->y()).margin(1e-6));
  }
  const cv::Mat pin = cam.RayTable(false);
  CHECK(pin.at<cv::Vec2f>(0, 0)[0] == Approx(-319.5 / cam.fx()));
}

TEST_CASE("Nadir mount: the camera looks down and the image top points forward", "[render][camera]") {
  const Eigen::Matrix3d R = CameraModel::R_BC();
  CHECK((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(R.determinant() == Approx(1.0));
  CHECK((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);  // view = body down
  const CameraModel cam{CameraParams{}};
  // Body at 50 m, yaw 0 (forward = east). A ground point ahead is above the image centre,
  // one to the right (south) is right of the centre.
  const Eigen::Isometry3d X_WC = cam.CameraPose(boomerang::render::PoseFromXyzRpy(0, 0, 50, 0, 0, 0));
  const auto ahead = cam.Project(X_WC, Eigen::Vector3d(10, 0, 0), false);
  const auto right = cam.Project(X_WC, Eigen::Vector3d(0, -10, 0), false);
  CHECK(ahead->y() < cam.cy() - 50);
  CHECK(ahead->x() == Approx(cam.cx()));
  CHECK(right->x() > cam.cx() + 50);
  CHECK(right->y() == Approx(cam.cy()));
}

TEST_CASE("The gimbal keeps the camera level and the mount offset applies", "[render][camera]") {
  CameraParams p;
  p.mount.gimbal_level = true;
  p.mount.p_BC = Eigen::Vector3d(0.1, 0.0, -0.05);
  const CameraModel cam(p);
  const Eigen::Isometry3d X_WB = boomerang::render::PoseFromXyzRpy(1, 2, 30, 0.2, -0.15, 0.7);
  const Eigen::Isometry3d X_WC = cam.CameraPose(X_WB);
  CHECK((X_WC.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  // Yaw kept: the image top (-y_C) points along the body's heading.
  const Eigen::Vector3d up_image = X_WC.linear() * Eigen::Vector3d(0, -1, 0);
  CHECK(std::atan2(up_image.y(), up_image.x()) == Approx(0.7));
  CHECK((X_WC.translation() - (X_WB.translation() + X_WB.linear() * p.mount.p_BC)).norm() < 1e-12);
}

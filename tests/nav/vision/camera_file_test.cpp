#include "nav/vision/camera_file.h"

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "nav/vision/camera_intrinsics_cv.h"
#include "tests/nav/vision/board_images.h"

namespace boomerang::nav {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "boomerang_camera_file_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

CameraIntrinsics Odd() {
  CameraIntrinsics c = testing::TestCamera();
  c.camera_matrix(0, 0) = 270.123456789012345;
  c.camera_matrix(1, 1) = 269.987654321;
  c.camera_matrix(0, 2) = 160.1 / 3.0;
  SetDistortion(c, cv::Vec<double, 5>(-0.1812345678901, 0.0512, 1.0 / 3000.0, -2e-4 / 3.0, 1e-3 / 7.0));
  return c;
}

}  // namespace

TEST_CASE("Camera file round-trips exactly", "[nav][vision][camera_file]") {
  const std::string path = TempPath("camera.yaml");
  CameraFile f{Odd(), 0.0612345, 23};
  WriteCameraFile(path, f);
  const CameraFile back = ReadCameraFile(path);
  CHECK(CvImageSize(back.intrinsics) == CvImageSize(f.intrinsics));
  for (int i = 0; i < 9; ++i) CHECK(CvCameraMatrix(back.intrinsics).val[i] == CvCameraMatrix(f.intrinsics).val[i]);
  for (int i = 0; i < 5; ++i) CHECK(back.intrinsics.distortion[i] == f.intrinsics.distortion[i]);
  CHECK(back.rms_px == f.rms_px);
  CHECK(back.views == 23);
}

TEST_CASE("Camera file errors name the file and key", "[nav][vision][camera_file]") {
  CHECK_THROWS_AS(ReadCameraFile(TempPath("does_not_exist.yaml")), CameraFileError);
  const std::string path = TempPath("no_matrix.yaml");
  std::ofstream(path) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  try {
    ReadCameraFile(path);
    FAIL("no exception");
  } catch (const CameraFileError& e) {
    CHECK_THAT(e.what(), Catch::Contains("camera_matrix") && Catch::Contains("no_matrix.yaml"));
  }
  CHECK_THROWS_AS(WriteCameraFile("/nonexistent_dir/x/camera.yaml", CameraFile{}), CameraFileError);
}

TEST_CASE("ROS camera_info layout", "[nav][vision][camera_file]") {
  const CameraIntrinsics c = Odd();
  const std::string path = TempPath("camera.ros.yaml");
  WriteRosCameraInfo(path, c, "imx219");
  const YAML::Node y = YAML::LoadFile(path);
  CHECK(y["image_width"].as<int>() == 320);
  CHECK(y["image_height"].as<int>() == 240);
  CHECK(y["camera_name"].as<std::string>() == "imx219");
  CHECK(y["distortion_model"].as<std::string>() == "plumb_bob");
  CHECK(y["camera_matrix"]["rows"].as<int>() == 3);
  CHECK(y["camera_matrix"]["cols"].as<int>() == 3);
  const auto k = y["camera_matrix"]["data"].as<std::vector<double>>();
  REQUIRE(k.size() == 9);
  for (int i = 0; i < 9; ++i) CHECK(k[static_cast<std::size_t>(i)] == CvCameraMatrix(c).val[i]);
  const auto d = y["distortion_coefficients"]["data"].as<std::vector<double>>();
  REQUIRE(d.size() == 5);
  for (int i = 0; i < 5; ++i) CHECK(d[static_cast<std::size_t>(i)] == c.distortion[i]);
  CHECK(y["rectification_matrix"]["data"].as<std::vector<double>>() == std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1});
  const auto p = y["projection_matrix"]["data"].as<std::vector<double>>();
  REQUIRE(p.size() == 12);
  CHECK(y["projection_matrix"]["cols"].as<int>() == 4);
  CHECK(p[0] == c.fx());
  CHECK(p[2] == c.cx());
  CHECK(p[3] == 0.0);
  CHECK(p[5] == c.fy());
  CHECK(p[10] == 1.0);
}

}  // namespace boomerang::nav

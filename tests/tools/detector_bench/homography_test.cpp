#include "tools/detector_bench/homography.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/camera_model.h"
#include "render/scene.h"
#include "tools/detector_bench/pair_set.h"

namespace boomerang::tools::detector_bench {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("boomerang_detector_bench_" + name)).string();
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("The pair homography maps every ground point exactly between two camera poses", "[rig][detector_bench]") {
  const render::CameraModel camera(BenchCameraParams());
  const cv::Matx33d k = camera.CameraMatrix();
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) K(r, c) = k(r, c);
  }
  const Eigen::Isometry3d X1 = camera.CameraPose(render::PoseFromXyzRpy(10, -20, 300, 0, 0, 1.57));
  // Rotated, higher, moved and tilted: a general perspective map.
  const Eigen::Isometry3d X2 = camera.CameraPose(render::PoseFromXyzRpy(60, 15, 420, 0.1, 0.35, 2.4));
  const cv::Matx33d H = ToCv(PairHomography(K, X1, X2));
  int checked = 0;
  for (double x = -100; x <= 100; x += 25) {
    for (double y = -100; y <= 100; y += 25) {
      const Eigen::Vector3d p_W(x, y, 0.0);
      const auto u1 = camera.Project(X1, p_W, false), u2 = camera.Project(X2, p_W, false);
      REQUIRE(u1);
      REQUIRE(u2);
      cv::Point2d mapped;
      REQUIRE(Apply(H, cv::Point2d(u1->x(), u1->y()), mapped));
      CHECK(std::abs(mapped.x - u2->x()) < 1e-7);
      CHECK(std::abs(mapped.y - u2->y()) < 1e-7);
      ++checked;
    }
  }
  CHECK(checked == 81);
  CHECK(H(2, 2) == Approx(1.0));
}

TEST_CASE("The Jacobian of a homography matches finite differences", "[rig][detector_bench]") {
  const cv::Matx33d H(1.1, 0.2, 5.0, -0.15, 0.9, -3.0, 1e-4, -2e-4, 1.0);
  const cv::Point2d p(120.0, 340.0);
  const cv::Matx22d J = Jacobian(H, p);
  const double h = 1e-4;
  cv::Point2d a, b, c, d;
  Apply(H, {p.x + h, p.y}, a);
  Apply(H, {p.x - h, p.y}, b);
  Apply(H, {p.x, p.y + h}, c);
  Apply(H, {p.x, p.y - h}, d);
  CHECK(J(0, 0) == Approx((a.x - b.x) / (2 * h)).epsilon(1e-6));
  CHECK(J(1, 0) == Approx((a.y - b.y) / (2 * h)).epsilon(1e-6));
  CHECK(J(0, 1) == Approx((c.x - d.x) / (2 * h)).epsilon(1e-6));
  CHECK(J(1, 1) == Approx((c.y - d.y) / (2 * h)).epsilon(1e-6));
}

TEST_CASE("Corner error is the mean corner distance between two homographies", "[rig][detector_bench]") {
  const cv::Matx33d I = cv::Matx33d::eye();
  CHECK(CornerError(I, I, {512, 512}) == 0.0);
  const cv::Matx33d shift(1, 0, 3, 0, 1, 4, 0, 0, 1);  // 5 px at every corner
  CHECK(CornerError(shift, I, {512, 512}) == Approx(5.0));
}

TEST_CASE("Homography files: OpenCV XML and YAML, the Oxford text, and bad ones", "[rig][detector_bench]") {
  const cv::Matx33d H(1.0, 0.1, 5.0, -0.2, 0.95, 7.5, 1e-5, 2e-5, 1.0);
  for (const char* ext : {".xml", ".yml"}) {
    const std::string path = TempPath(std::string("h") + ext);
    {
      cv::FileStorage fs(path, cv::FileStorage::WRITE);
      fs << "H" << cv::Mat(H);
    }
    const cv::Matx33d got = ReadHomography(path);
    CHECK(cv::norm(got - H) < 1e-12);
    std::filesystem::remove(path);
  }
  // A FileStorage file whose matrix is not named H.
  const std::string other = TempPath("other.yml");
  {
    cv::FileStorage fs(other, cv::FileStorage::WRITE);
    fs << "homography" << cv::Mat(H * 2.0);
  }
  CHECK(cv::norm(ReadHomography(other) - H) < 1e-12);  // normalised to H(2, 2) = 1
  std::filesystem::remove(other);

  // Oxford: three rows of three numbers (here the graf dataset's H1to2p).
  const std::string oxford = TempPath("H1to2p");
  Write(oxford,
        "   8.7976964e-01   3.1245438e-01  -3.9430589e+01\n  -1.8389418e-01   9.3847198e-01   1.5315784e+02\n"
        "   1.9641425e-04  -1.6015275e-05   1.0000000e+00\n");
  const cv::Matx33d ox = ReadHomography(oxford);
  CHECK(ox(0, 0) == Approx(0.87976964));
  CHECK(ox(1, 2) == Approx(153.15784));
  CHECK(ox(2, 0) == Approx(1.9641425e-04));

  Write(oxford, "1 0 0\n0 1 0\n");
  CHECK_THROWS_WITH(ReadHomography(oxford), Catch::Contains("expected 9 numbers"));
  Write(oxford, "1 0 0\n0 1 zero\n0 0 1\n");
  CHECK_THROWS_WITH(ReadHomography(oxford), Catch::Contains("'zero' is not a number"));
  Write(oxford, "0 0 0\n0 0 0\n0 0 1\n");
  CHECK_THROWS_WITH(ReadHomography(oxford), Catch::Contains("singular"));
  std::filesystem::remove(oxford);
  CHECK_THROWS_WITH(ReadHomography("/no/such/H"), Catch::Contains("cannot open"));
}

}  // namespace boomerang::tools::detector_bench

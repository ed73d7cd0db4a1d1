#include "render/orthophoto.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "render/input_error.h"
#include "render/world.h"
#include "test_worlds.h"
#include "tests/support/skip.h"

using namespace boomerang::render;
using boomerang::render::testing::TempDir;
using boomerang::render::testing::WriteOrthoFiles;
using boomerang::render::testing::WriteText;

namespace {
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("The world origin of an orthophoto is its centre, x east, y north", "[render][orthophoto]") {
  WorldFile wf;
  wf.a = 2.0;
  wf.e = -2.0;
  wf.c = 100.0;
  wf.f = 500.0;
  const Orthophoto o(cv::Mat(11, 21, CV_8UC3, cv::Scalar::all(0)), wf, 0.5, "mem");
  CHECK(o.metres_per_pixel() == Approx(1.0));  // 2 units of 0.5 m
  CHECK((o.WorldToPixel(Eigen::Vector2d(0, 0)) - Eigen::Vector2d(10, 5)).norm() < 1e-12);
  CHECK((o.WorldToPixel(Eigen::Vector2d(3, 2)) - Eigen::Vector2d(13, 3)).norm() < 1e-12);  // east = +col, north = -row
  CHECK((o.origin_map() - Eigen::Vector2d(120.0, 490.0)).norm() < 1e-12);
  const auto world = World::FromOrthophoto(std::make_shared<Orthophoto>(o), 0);
  CHECK(world->extent_min().x() == Approx(-10.5));
  CHECK(world->extent_max().y() == Approx(5.5));
}

TEST_CASE("A rotated world file round-trips", "[render][orthophoto]") {
  WorldFile wf;
  wf.a = 0.8;
  wf.d = 0.6;
  wf.b = 0.6;
  wf.e = -0.8;
  const Orthophoto o(cv::Mat(50, 60, CV_8UC3, cv::Scalar::all(0)), wf, 1.0, "mem");
  const Eigen::Vector2d px(17.25, 33.5);
  CHECK((o.WorldToPixel(o.PixelToWorld(px)) - px).norm() < 1e-12);
  CHECK(o.metres_per_pixel() == Approx(1.0));
}

TEST_CASE("Load reads the image, its sidecar world file and the WKT unit", "[render][orthophoto]") {
  TempDir dir;
  WriteOrthoFiles(dir.path(), "field", 64, 48, 2.0, true);
  OrthophotoParams p;
  p.image = "field.png";
  const auto o = Orthophoto::Load(p, dir.path());
  CHECK(o->width() == 64);
  CHECK(o->unit_name() == "foot");
  CHECK(o->metres_per_pixel() == Approx(2.0 * 0.3048));
  // An explicit unit wins over the WKT.
  p.unit_m = 1.0;
  CHECK(Orthophoto::Load(p, dir.path())->metres_per_pixel() == Approx(2.0));
}

TEST_CASE("Orthophoto input errors name the file", "[render][orthophoto]") {
  TempDir dir;
  OrthophotoParams p;
  p.image = dir.File("missing.jpg");
  CHECK(ErrorOf([&] { Orthophoto::Load(p, ""); }) == dir.File("missing.jpg") + ": orthophoto image not found");
  WriteText(dir.File("junk.jpg"), "this is not a jpeg");
  p.image = dir.File("junk.jpg");
  CHECK(ErrorOf([&] { Orthophoto::Load(p, ""); }) ==
        dir.File("junk.jpg") + ": cannot read the orthophoto image (unreadable or not an image)");
  WriteOrthoFiles(dir.path(), "nowld", 8, 8, 1.0, false);
  std::filesystem::remove(dir.File("nowld.pgw"));
  p.image = dir.File("nowld.png");
  CHECK(ErrorOf([&] { Orthophoto::Load(p, ""); }).find("no world file") != std::string::npos);
  WriteOrthoFiles(dir.path(), "badwld", 8, 8, 1.0, false);
  WriteText(dir.File("badwld.pgw"), "1\n0\n0\nminus one\n0\n0\n");
  p.image = dir.File("badwld.png");
  CHECK(ErrorOf([&] { Orthophoto::Load(p, ""); }) ==
        dir.File("badwld.pgw") + ":4: world file: expected a number, got 'minus one'");
  // A relative path not found anywhere lists where it looked.
  p.image = "ground/nowhere/none.jpg";
  CHECK(ErrorOf([&] { Orthophoto::Load(p, dir.path()); }).find("looked in") != std::string::npos);
}

TEST_CASE("The Autzen orthophoto: 3248 x 4385 px at 0.3048 m", "[render][orthophoto][autzen]") {
  WorldParams wp;
  wp.type = WorldParams::Type::kOrthophoto;
  wp.orthophoto.image = "ground/autzen/autzen.jpg";
  std::shared_ptr<const World> world;
  try {
    world = World::Load(wp);
  } catch (const InputError& e) {
    BOOMERANG_SKIP("the Autzen data pack is not on the data search path (" << e.what() << ")");
  }
  const Orthophoto& o = *world->orthophoto();
  CHECK(o.width() == 3248);
  CHECK(o.height() == 4385);
  CHECK(o.metres_per_pixel() == Approx(0.3048));
  const Eigen::Vector2d size = world->extent_max() - world->extent_min();
  CHECK(size.x() == Approx(3248 * 0.3048));
  CHECK(size.y() == Approx(4385 * 0.3048));
  CHECK(world->Describe().find("unit foot") != std::string::npos);
}

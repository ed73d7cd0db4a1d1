// rig/config/render_config: the YAML binding of camera and world files.
#include "rig/config/render_config.h"

#include <catch2/catch.hpp>

#include "render/camera_model.h"
#include "test_worlds.h"

using boomerang::rig::ConfigError;
using namespace boomerang;
using render::testing::TempDir;
using render::testing::WriteText;

namespace {
const std::string kData = std::string(BOOMERANG_SOURCE_DIR) + "/data";
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("The shipped camera files bind and give the documented intrinsics", "[render][config]") {
  const render::CameraParams p640 = rig::LoadCameraParams(kData + "/cameras/imx219_640x480.yaml");
  const render::CameraModel c640(p640);
  CHECK(c640.fx() == Approx(529.617).margin(0.001));
  CHECK(p640.distortion.k1 == render::CameraParams{}.distortion.k1);
  CHECK(p640.rate_hz == 20.0);
  CHECK(p640.contrast == 1.0);
  const render::CameraModel c512(rig::LoadCameraParams(kData + "/cameras/imx219_512x512.yaml"));
  CHECK(c512.width() == 512);
  CHECK(c512.fx() == Approx(564.007).margin(0.001));
}

TEST_CASE("Camera YAML errors name the file, line and key", "[render][config]") {
  TempDir dir;
  WriteText(dir.File("c.yaml"), "width: 640\nheight: 0\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("c.yaml")); }) ==
        dir.File("c.yaml") + ":2: key 'height': value 0 out of range: must be in [1, 8192]");
  WriteText(dir.File("d.yaml"), "distortion:\n  k1: -0.2\n  k4: 0.1\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("d.yaml")); }) ==
        dir.File("d.yaml") + ":3: key 'distortion.k4': unknown key");
  WriteText(dir.File("e.yaml"), "cx: 300\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("e.yaml")); }).find("give fx too") != std::string::npos);
  WriteText(dir.File("f.yaml"), "mount:\n  gimbal_level: maybe\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("f.yaml")); }) ==
        dir.File("f.yaml") + ":2: key 'mount.gimbal_level': expected true or false");
}

TEST_CASE("The camera's contrast binds from YAML next to exposure_gain", "[render][config]") {
  TempDir dir;
  WriteText(dir.File("a.yaml"), "exposure_gain: 1.25\ncontrast: 1.75\n");
  const render::CameraParams p = rig::LoadCameraParams(dir.File("a.yaml"));
  CHECK(p.exposure_gain == 1.25);
  CHECK(p.contrast == 1.75);
  WriteText(dir.File("b.yaml"), "exposure_gain: 1.0\ncontrast: high\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("b.yaml")); }) ==
        dir.File("b.yaml") + ":2: key 'contrast': expected a number, got 'high'");
  WriteText(dir.File("c.yaml"), "contrast: [2, 3]\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("c.yaml")); }).find(":1: key 'contrast': expected a number") !=
        std::string::npos);
  WriteText(dir.File("d.yaml"), "contrast: 5\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("d.yaml")); }).find(":1: key 'contrast': value 5 out of range") !=
        std::string::npos);
  WriteText(dir.File("e.yaml"), "contrast: 0\n");
  CHECK(ErrorOf([&] { rig::LoadCameraParams(dir.File("e.yaml")); }).find("key 'contrast'") != std::string::npos);
}

TEST_CASE("The shipped world files bind", "[render][config]") {
  const render::WorldParams gen = rig::LoadWorldParams(kData + "/worlds/generated.yaml");
  CHECK(gen.type == render::WorldParams::Type::kGenerated);
  CHECK(gen.generated.size_m == 4096.0);
  const render::WorldParams autzen = rig::LoadWorldParams(kData + "/worlds/autzen.yaml");
  CHECK(autzen.type == render::WorldParams::Type::kOrthophoto);
  CHECK(autzen.orthophoto.image == "ground/autzen/autzen.jpg");
  CHECK(autzen.base_dir == kData + "/worlds");
}

TEST_CASE("World YAML errors name the file, line and key", "[render][config]") {
  TempDir dir;
  WriteText(dir.File("a.yaml"), "type: orthophoto\nseed: 3\nimage: x.jpg\n");
  CHECK(ErrorOf([&] { rig::LoadWorldParams(dir.File("a.yaml")); }) ==
        dir.File("a.yaml") + ":2: key 'seed': only for type: generated");
  WriteText(dir.File("b.yaml"), "type: mars\n");
  CHECK(ErrorOf([&] { rig::LoadWorldParams(dir.File("b.yaml")); }).find("'mars' is not one of") != std::string::npos);
  WriteText(dir.File("c.yaml"), "type: orthophoto\n");
  CHECK(ErrorOf([&] { rig::LoadWorldParams(dir.File("c.yaml")); }).find("key 'image'") != std::string::npos);
  WriteText(dir.File("d.yaml"), "type: generated\nsize_m: 10\n");
  CHECK(ErrorOf([&] { rig::LoadWorldParams(dir.File("d.yaml")); }) ==
        dir.File("d.yaml") + ":2: key 'size_m': value 10 out of range: must be in [100, 100000]");
}

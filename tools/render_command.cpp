#include "tools/render_command.h"

#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "render/data_path.h"
#include "render/renderer.h"
#include "rig/base/bad_input.h"
#include "rig/config/render_config.h"
#include "tools/exit_codes.h"

namespace boomerang::tools {

namespace {

std::vector<double> ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(x)) {
      throw BadInput("--pose: '" + item + "' is not a number");
    }
    v.push_back(x);
  }
  if (v.size() != 6) {
    throw BadInput("--pose: expected x,y,z,roll,pitch,yaw (6 numbers: metres, radians), got '" + text + "'");
  }
  return v;
}

bool IsYaml(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

int RenderFrame(const RenderCommandOptions& options, std::ostream& out) {
  if (options.out.empty()) throw BadInput("--out: no output file given");
  const std::vector<double> pose = ParsePose(options.pose);
  render::CameraParams camera_params;
  if (!options.camera.empty()) camera_params = rig::LoadCameraParams(options.camera);
  const std::string world_path = render::ResolveWorldArgument(options.world);
  render::WorldParams world_params;
  if (IsYaml(world_path)) {
    world_params = rig::LoadWorldParams(world_path);
  } else {
    world_params.type = render::WorldParams::Type::kOrthophoto;
    world_params.orthophoto.image = world_path;
  }
  const std::shared_ptr<const render::World> world = render::World::Load(world_params);

  const render::CameraModel camera(camera_params);
  render::Renderer renderer(camera, world);
  render::BodyState body;
  body.X_WB = render::PoseFromXyzRpy(pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]);
  Rng noise = Rng::Stream(1, "render/camera/noise");
  render::Scene scene = render::MakeScene(camera, body, noise);
  scene.distortion = !options.no_distortion;
  const cv::Mat frame = renderer.Render(scene);
  bool written = false;
  try {
    written = cv::imwrite(options.out, frame);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw BadInput(options.out + ": cannot write the image (bad directory or unknown extension)");
  out << "rendered " << camera.width() << "x" << camera.height() << (scene.distortion ? "" : " (no distortion)")
      << " over " << world->Describe() << "\n  backend: " << renderer.backend_name() << "\n  wrote " << options.out
      << "\n";
  return kExitOk;
}

}  // namespace

int RunRenderCommand(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
  return RunReportingErrors([&] { return RenderFrame(options, out); }, err);
}

int RunRenderCommand(const RenderCommandOptions& options) { return RunRenderCommand(options, std::cout, std::cerr); }

}  // namespace boomerang::tools

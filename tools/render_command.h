#pragma once
// `boomerang render`: one frame to an image file.
//   boomerang render --world WORLD --pose x,y,z,roll,pitch,yaw [--camera CAMERA.yaml]
//                    [--no-distortion] --out frame.png
// WORLD: a world YAML, a name in data/worlds/ (e.g. generated, autzen), or an orthophoto
// image with a world file beside it. The pose is the body's, in the world frame (metres,
// radians; z the height above the ground plane; R = Rz(yaw) Ry(pitch) Rx(roll)).
#include <iosfwd>
#include <string>

namespace boomerang::tools {

struct RenderCommandOptions {
  std::string world;
  std::string pose;    // "x,y,z,roll,pitch,yaw"
  std::string camera;  // camera YAML; empty = the built-in IMX219 640x480 (data/cameras/imx219_640x480.yaml)
  bool no_distortion = false;
  std::string out;
};

// Exit codes as tools/exit_codes.h: 0 on success; 2 for bad input (the message on err
// names the file, and line and key for YAML); 1 when the renderer itself fails (no EGL).
int RunRenderCommand(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);
int RunRenderCommand(const RenderCommandOptions& options);

}  // namespace boomerang::tools

#pragma once
// YAML -> render::CameraParams and render::WorldParams (the renderer never sees YAML),
// along their parameter lists. Errors are ConfigError naming the file, line and dotted
// key (exit code 2 in the CLI).
#include <string>

#include "render/camera_params.h"
#include "render/world_params.h"
#include "rig/config/config_node.h"

namespace boomerang::rig {

// The keys of data/cameras/*.yaml (missing keys keep the values `params` holds).
render::CameraParams LoadCameraParams(const std::string& path);

// Binds a world description (data/worlds/*.yaml): its type first, then that type's keys;
// a key of the other type is an error that says so.
void BindWorldParams(ConfigNode& node, render::WorldParams& out);
// ... from a file; base_dir becomes the YAML's directory.
render::WorldParams LoadWorldParams(const std::string& path);

}  // namespace boomerang::rig

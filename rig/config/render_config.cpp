#include "rig/config/render_config.h"

#include <filesystem>

namespace boomerang::rig {

void BindCameraParams(ConfigNode& node, render::CameraParams& out) {
  node.Get("focal_length_mm", out.focal_length_mm, Range::Positive());
  node.Get("pixel_size_um", out.pixel_size_um, Range::Positive());
  node.Get("sensor_width_px", out.sensor_width_px, Range::Between(1, 100000));
  node.Get("sensor_height_px", out.sensor_height_px, Range::Between(1, 100000));
  node.Get("width", out.width, Range::Between(1, 8192));
  node.Get("height", out.height, Range::Between(1, 8192));
  node.Get("fx", out.fx, Range::NonNegative());
  node.Get("fy", out.fy, Range::NonNegative());
  node.Get("cx", out.cx);
  node.Get("cy", out.cy);
  if ((node.Has("fy") || node.Has("cx") || node.Has("cy")) && !(out.fx > 0.0)) {
    node.Fail("fx", "fy, cx and cy are used only with fx > 0 (a calibrated camera): give fx too");
  }
  ConfigNode dist = node.Child("distortion");
  dist.Get("k1", out.distortion.k1);
  dist.Get("k2", out.distortion.k2);
  dist.Get("p1", out.distortion.p1);
  dist.Get("p2", out.distortion.p2);
  dist.Get("k3", out.distortion.k3);
  dist.Finish();
  node.Get("rate_hz", out.rate_hz, Range::Between(1e-6, 1000.0));
  ConfigNode mount = node.Child("mount");
  mount.Get("p_BC", out.p_BC);
  mount.Get("gimbal_level", out.gimbal_level);
  mount.Finish();
  node.Get("exposure_gain", out.exposure_gain, Range::Between(1e-6, 16.0));
  node.Get("contrast", out.contrast, Range::Between(1e-6, 4.0));
  node.Get("noise_sigma", out.noise_sigma, Range::Between(0.0, 64.0));
  node.Get("exposure_time_s", out.exposure_time_s, Range::Between(0.0, 0.1));
  node.Get("blur_samples", out.blur_samples, Range::Between(2, 64));
  node.Get("mono", out.mono);
  node.Finish();
}

render::CameraParams LoadCameraParams(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  render::CameraParams params;
  BindCameraParams(root, params);
  return params;
}

void BindWorldParams(ConfigNode& node, render::WorldParams& out) {
  std::string type = out.type == render::WorldParams::Type::kOrthophoto ? "orthophoto" : "generated";
  node.GetChoice("type", type, {"orthophoto", "generated"});
  const bool ortho = type == "orthophoto";
  out.type = ortho ? render::WorldParams::Type::kOrthophoto : render::WorldParams::Type::kGenerated;
  for (const char* key : {"image", "world_file", "srs_file", "unit_m"}) {
    if (!ortho && node.Has(key)) node.Fail(key, "only for type: orthophoto");
  }
  for (const char* key : {"seed", "size_m"}) {
    if (ortho && node.Has(key)) node.Fail(key, "only for type: generated");
  }
  if (ortho) {
    if (!node.Has("image")) node.Fail("image", "an orthophoto world needs image: PATH");
    node.Get("image", out.orthophoto.image);
    node.Get("world_file", out.orthophoto.world_file);
    node.Get("srs_file", out.orthophoto.srs_file);
    node.Get("unit_m", out.orthophoto.unit_m, Range::NonNegative());
  } else {
    node.Get("seed", out.generated.seed);
    node.Get("size_m", out.generated.size_m, Range::Between(100.0, 100000.0));
  }
  node.Get("fill_grey", out.fill_grey, Range::Between(0, 255));
  node.Finish();
}

render::WorldParams LoadWorldParams(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  render::WorldParams params;
  BindWorldParams(root, params);
  params.base_dir = std::filesystem::path(path).parent_path().string();
  return params;
}

}  // namespace boomerang::rig

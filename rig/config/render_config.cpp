#include "rig/config/render_config.h"

#include <filesystem>
#include <set>

#include "rig/config/param_binder.h"
#include "rig/config/param_table.h"

namespace boomerang::rig {

namespace {
// The keys a list names (the rows of its table).
template <class P>
std::set<std::string> KeysOf(P params) {
  std::set<std::string> keys;
  for (const ParamRow& row : MakeParamTable("", params).rows) keys.insert(row.key);
  return keys;
}
}  // namespace

render::CameraParams LoadCameraParams(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  render::CameraParams params;
  Bind(root, params);
  return params;
}

void BindWorldParams(ConfigNode& node, render::WorldParams& out) {
  // The type decides which keys the world has: read it first, and name the mistake when
  // a key of the other type is given.
  std::string type = NameOf(render::WorldParams::kTypeNames, out.type);
  node.GetChoice("type", type, {"generated", "orthophoto"});
  out.type = *ValueOf(render::WorldParams::kTypeNames, type);
  const bool ortho = out.type == render::WorldParams::Type::kOrthophoto;
  const std::set<std::string> other =
      ortho ? KeysOf(render::GeneratedWorldParams{}) : KeysOf(render::OrthophotoParams{});
  for (const std::string& key : other) {
    if (node.Has(key)) node.Fail(key, std::string("only for type: ") + (ortho ? "generated" : "orthophoto"));
  }
  Bind(node, out);
}

render::WorldParams LoadWorldParams(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  render::WorldParams params;
  BindWorldParams(root, params);
  params.base_dir = std::filesystem::path(path).parent_path().string();
  return params;
}

}  // namespace boomerang::rig

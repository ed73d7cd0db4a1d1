#pragma once
// Parameters of a ground world: a georeferenced orthophoto, or the generated world.
// GL-free and YAML-free: the lists in Serialize (rig/base/params.h) name the keys of a
// world YAML, their units and ranges.
#include <cstdint>
#include <string>

#include "rig/base/params.h"

namespace boomerang::render {

struct OrthophotoParams {
  // The image (anything OpenCV reads). A relative path is looked up next to the world
  // YAML, then in each BOOMERANG_DATA directory, then in <repo>/../shared/data.
  std::string image;
  // ESRI world file (6 lines A, D, B, E, C, F). Empty = the image's sidecar
  // (<stem>.wld, <stem>.<e1><e3>w, <stem>.<ext>w).
  std::string world_file;
  // Coordinate system WKT, for the linear unit. Empty = <stem>.prj, <stem>.wkt,
  // <stem>-srs.wkt; none found = metres.
  std::string srs_file;
  // Metres per world-file unit. 0 = from the WKT's UNIT (metre when there is none).
  double unit_m = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("image", image);
    a->Required("image", "an orthophoto world needs image: PATH");
    a->Visit("world_file", world_file);
    a->Visit("srs_file", srs_file);
    a->Visit("unit_m", unit_m, "m", Range::NonNegative());
  }
};

struct GeneratedWorldParams {
  // Everything in the world follows from this seed.
  std::uint64_t seed = 1;
  // Side of the square world, m, centred on the origin.
  double size_m = 4096.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("seed", seed);
    a->Visit("size_m", size_m, "m", Range::Between(100, 100000));
  }
};

struct WorldParams {
  enum class Type { kGenerated, kOrthophoto };
  static inline const EnumNames<Type> kTypeNames = {{"generated", Type::kGenerated}, {"orthophoto", Type::kOrthophoto}};
  Type type = Type::kGenerated;
  OrthophotoParams orthophoto;
  GeneratedWorldParams generated;
  // Grey level of every pixel whose ray misses the world (outside its extent, or above
  // the horizon). Black by default, like an orthophoto's no-data.
  int fill_grey = 0;
  // Directory of the YAML that described this world ("" when built in code): the first
  // place a relative image path is looked for.
  std::string base_dir;

  // The keys of the world's type: a world YAML holds those of its type only.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Enum("type", type, kTypeNames);
    if (type == Type::kOrthophoto) {
      a->Inline(orthophoto);
    } else {
      a->Inline(generated);
    }
    a->Visit("fill_grey", fill_grey, "grey level", Range::Between(0, 255));
  }
};

}  // namespace boomerang::render

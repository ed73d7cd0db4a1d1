#pragma once
// The grid map's cell size, merging and per-cell cap (nav/mapping/grid_map.h).

#include "rig/base/params.h"

namespace boomerang::nav {

struct GridMapParams {
  // Side of a cell, m.
  double cell_size_m = 10.0;
  // A new point merges with an existing one at most this far away, m (at most a cell).
  double merge_radius_m = 1.0;
  // ... and whose descriptor differs by at most this many bits.
  int merge_max_hamming = 40;
  // Most points per cell; beyond it the weakest (fewest times seen, then lowest
  // strength) is dropped.
  int max_points_per_cell = 200;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("cell_size_m", cell_size_m, "m", Range::Above(0, 10000));
    a->Visit("merge_radius_m", merge_radius_m, "m", Range::NonNegative());
    a->Check(merge_radius_m <= cell_size_m, "merge_radius_m", "must not exceed cell_size_m");
    a->Visit("merge_max_hamming", merge_max_hamming, "bits", Range::Between(0, 256));
    a->Visit("max_points_per_cell", max_points_per_cell, "", Range::Between(1, 1000000));
  }
};

}  // namespace boomerang::nav

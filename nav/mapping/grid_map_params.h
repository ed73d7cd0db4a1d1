#pragma once
// The grid map's cell size, merging and per-cell cap (nav/mapping/grid_map.h).

namespace boomerang::nav {

struct GridMapParams {
  // Side of a cell, m. (0, 10000].
  double cell_size_m = 10.0;
  // A new point merges with an existing one at most this far away, m. [0, cell_size_m].
  double merge_radius_m = 1.0;
  // ... and whose descriptor differs by at most this many bits. [0, 256].
  int merge_max_hamming = 40;
  // Most points per cell; beyond it the weakest (fewest times seen, then lowest
  // strength) is dropped. [1, 1000000].
  int max_points_per_cell = 200;
};

}  // namespace boomerang::nav

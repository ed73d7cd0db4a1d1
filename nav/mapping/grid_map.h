#pragma once
// The paper's map: a grid of square cells on the ground (10 m by default), each holding
// the feature points seen there: world position, 32-byte ORB descriptor, strength and
// how often seen. A new point merges with a matching one nearby (same or neighbouring
// cell); a cap per cell bounds memory. Cells live in a std::map keyed by (ix, iy), so
// every iteration, query and file is in one deterministic order.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/mapping/grid_map_params.h"
#include "rig/base/bad_input.h"
#include "rig/base/msgs/nav_report.h"

namespace boomerang::nav {

struct MapPoint {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // m, world (ENU) x, y on the ground
  std::array<std::uint8_t, 32> descriptor{};      // ORB
  float strength = 0.0f;                          // detector response (larger = stronger)
  std::uint32_t times_seen = 1;                   // observations merged into this point
  // The mapper's frame counter when the point was first seen: localisation can skip
  // points younger than a few seconds (matching a frame against what the frame before it
  // just put there would be odometry posing as an absolute fix).
  std::uint32_t first_frame = 0;
};

// A map file that cannot be read: names the file and what is wrong with it.
class MapFileError : public BadInput {
 public:
  using BadInput::BadInput;
};

class GridMap {
 public:
  struct CellKey {
    std::int32_t ix = 0;
    std::int32_t iy = 0;
    auto operator<=>(const CellKey&) const = default;
  };
  enum class InsertResult { kAdded, kMerged, kDropped };

  static constexpr std::uint32_t kFileVersion = 2;  // 2: MapPoint::first_frame

  // Throws std::invalid_argument for params out of range.
  explicit GridMap(const GridMapParams& params = {});

  // Merges `point` into the best match (smallest Hamming distance, then nearest) within
  // merge_radius_m and merge_max_hamming: running mean of the positions weighted by
  // times_seen, times_seen summed, strength the larger, first_frame the earlier. Else adds it. kDropped: the cell
  // was full and the new point was its weakest.
  InsertResult Insert(const MapPoint& point);

  // Points within `radius_m` of `center` (cell order, then insertion order in a cell).
  std::vector<MapPoint> Query(const Eigen::Vector2d& center, double radius_m) const;
  void Query(const Eigen::Vector2d& center, double radius_m, std::vector<MapPoint>& out) const;

  CellKey KeyOf(const Eigen::Vector2d& p_W) const;
  msgs::MapStats Stats() const;
  const std::map<CellKey, std::vector<MapPoint>>& cells() const { return cells_; }
  const GridMapParams& params() const { return params_; }

  // Binary file: magic, version, params, cells and points (little-endian), FNV-1a 64
  // checksum. Save throws MapFileError if the file cannot be written; Load throws it for
  // a missing, truncated, corrupt, foreign (bad magic) or other-version file.
  void Save(const std::string& path) const;
  static GridMap Load(const std::string& path);
  std::vector<std::uint8_t> Serialise() const;
  // `source` names the data in error messages (the file path).
  static GridMap Deserialise(const std::vector<std::uint8_t>& bytes, const std::string& source);

 private:
  // Adds to the point's cell, enforcing the cap; false if the point itself was dropped.
  bool AddToCell(const MapPoint& point);

  GridMapParams params_;
  std::map<CellKey, std::vector<MapPoint>> cells_;
  std::size_t points_ = 0;
};

}  // namespace boomerang::nav

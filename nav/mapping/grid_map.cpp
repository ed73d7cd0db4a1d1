#include "nav/mapping/grid_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "nav/mapping/hamming.h"

namespace boomerang::nav {
namespace {

constexpr std::array<char, 8> kMagic = {'B', 'M', 'R', 'G', 'M', 'A', 'P', '\0'};
constexpr std::size_t kPointBytes = 8 + 8 + 32 + 4 + 4 + 4;

// Kept before `b` when a cell is full: seen more often, then stronger.
bool Keeps(const MapPoint& a, const MapPoint& b) {
  if (a.times_seen != b.times_seen) return a.times_seen > b.times_seen;
  return a.strength > b.strength;
}

std::uint64_t Fnv1a64(const std::uint8_t* data, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void U32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void U64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void F32(float v) { U32(std::bit_cast<std::uint32_t>(v)); }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  void Bytes(const std::uint8_t* p, std::size_t n) { out_.insert(out_.end(), p, p + n); }

 private:
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  Reader(const std::vector<std::uint8_t>& in, std::size_t end, const std::string& source)
      : in_(in), end_(end), source_(source) {}
  std::uint32_t U32(const char* what) {
    Need(4, what);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in_[pos_++]) << (8 * i);
    return v;
  }
  std::uint64_t U64(const char* what) {
    Need(8, what);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(in_[pos_++]) << (8 * i);
    return v;
  }
  std::int32_t I32(const char* what) { return static_cast<std::int32_t>(U32(what)); }
  float F32(const char* what) { return std::bit_cast<float>(U32(what)); }
  double F64(const char* what) { return std::bit_cast<double>(U64(what)); }
  void Bytes(std::uint8_t* p, std::size_t n, const char* what) {
    Need(n, what);
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return end_ - pos_; }
  [[noreturn]] void Fail(const std::string& why) const { throw MapFileError("map file '" + source_ + "': " + why); }

 private:
  void Need(std::size_t n, const char* what) const {
    if (end_ - pos_ < n) {
      Fail(std::string("truncated (") + std::to_string(in_.size()) + " bytes; ends inside the " + what + ")");
    }
  }
  const std::vector<std::uint8_t>& in_;
  std::size_t end_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

void CheckParams(const GridMapParams& p) { ValidateParams("map", p); }

}  // namespace

GridMap::GridMap(const GridMapParams& params) : params_(params) { CheckParams(params); }

GridMap::CellKey GridMap::KeyOf(const Eigen::Vector2d& p_W) const {
  // Clamped so that a wild estimate cannot overflow the key.
  const auto index = [&](double v) {
    const double i = std::floor(v / params_.cell_size_m);
    return static_cast<std::int32_t>(std::clamp(i, -1e9, 1e9));
  };
  return {index(p_W.x()), index(p_W.y())};
}

bool GridMap::AddToCell(const MapPoint& point) {
  std::vector<MapPoint>& cell = cells_[KeyOf(point.p_W)];
  if (static_cast<int>(cell.size()) < params_.max_points_per_cell) {
    cell.push_back(point);
    ++points_;
    return true;
  }
  // Full: replace the weakest if the new one beats it (the first weakest, deterministically).
  auto weakest = cell.begin();
  for (auto it = cell.begin(); it != cell.end(); ++it) {
    if (Keeps(*weakest, *it)) weakest = it;
  }
  if (!Keeps(point, *weakest)) return false;
  *weakest = point;
  return true;
}

GridMap::InsertResult GridMap::Insert(const MapPoint& point) {
  if (!point.p_W.allFinite()) throw std::invalid_argument("GridMap::Insert: point position not finite");
  const CellKey key = KeyOf(point.p_W);
  const double r2 = params_.merge_radius_m * params_.merge_radius_m;
  std::vector<MapPoint>* best_cell = nullptr;
  std::size_t best_index = 0;
  int best_bits = std::numeric_limits<int>::max();
  double best_d2 = 0.0;
  for (std::int32_t dx = -1; dx <= 1; ++dx) {
    for (std::int32_t dy = -1; dy <= 1; ++dy) {
      const auto it = cells_.find({key.ix + dx, key.iy + dy});
      if (it == cells_.end()) continue;
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        const MapPoint& q = it->second[i];
        const double d2 = (q.p_W - point.p_W).squaredNorm();
        if (d2 > r2) continue;
        const int bits = HammingDistance(q.descriptor, point.descriptor);
        if (bits > params_.merge_max_hamming) continue;
        if (bits < best_bits || (bits == best_bits && d2 < best_d2)) {
          best_cell = &it->second;
          best_index = i;
          best_bits = bits;
          best_d2 = d2;
        }
      }
    }
  }
  if (best_cell == nullptr) return AddToCell(point) ? InsertResult::kAdded : InsertResult::kDropped;

  MapPoint merged = (*best_cell)[best_index];
  const double n_old = merged.times_seen, n_new = point.times_seen;
  merged.p_W = (merged.p_W * n_old + point.p_W * n_new) / (n_old + n_new);
  merged.times_seen += point.times_seen;
  merged.strength = std::max(merged.strength, point.strength);
  merged.first_frame = std::min(merged.first_frame, point.first_frame);
  const CellKey old_key = KeyOf((*best_cell)[best_index].p_W);
  if (KeyOf(merged.p_W) == old_key) {
    (*best_cell)[best_index] = merged;
  } else {
    // The mean moved across a cell border: the point moves with it.
    best_cell->erase(best_cell->begin() + static_cast<std::ptrdiff_t>(best_index));
    --points_;
    if (best_cell->empty()) cells_.erase(old_key);
    AddToCell(merged);
  }
  return InsertResult::kMerged;
}

void GridMap::Query(const Eigen::Vector2d& center, double radius_m, std::vector<MapPoint>& out) const {
  out.clear();
  if (!(radius_m >= 0.0) || !center.allFinite()) return;
  const CellKey lo = KeyOf(center - Eigen::Vector2d::Constant(radius_m));
  const CellKey hi = KeyOf(center + Eigen::Vector2d::Constant(radius_m));
  const double r2 = radius_m * radius_m;
  for (auto it = cells_.lower_bound({lo.ix, std::numeric_limits<std::int32_t>::min()});
       it != cells_.end() && it->first.ix <= hi.ix; ++it) {
    if (it->first.iy < lo.iy || it->first.iy > hi.iy) continue;
    for (const MapPoint& p : it->second) {
      if ((p.p_W - center).squaredNorm() <= r2) out.push_back(p);
    }
  }
}

std::vector<MapPoint> GridMap::Query(const Eigen::Vector2d& center, double radius_m) const {
  std::vector<MapPoint> out;
  Query(center, radius_m, out);
  return out;
}

msgs::MapStats GridMap::Stats() const {
  msgs::MapStats s;
  s.cells = cells_.size();
  s.points = points_;
  // A std::map node holds three pointers and a colour besides the key and the vector.
  constexpr std::size_t kNode = 4 * sizeof(void*) + sizeof(CellKey) + sizeof(std::vector<MapPoint>);
  s.bytes = sizeof(GridMap) + s.cells * kNode;
  for (const auto& [key, cell] : cells_) s.bytes += cell.capacity() * sizeof(MapPoint);
  return s;
}

std::vector<std::uint8_t> GridMap::Serialise() const {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(64 + cells_.size() * 12 + points_ * kPointBytes);
  Writer w(bytes);
  w.Bytes(reinterpret_cast<const std::uint8_t*>(kMagic.data()), kMagic.size());
  w.U32(kFileVersion);
  w.F64(params_.cell_size_m);
  w.F64(params_.merge_radius_m);
  w.I32(params_.merge_max_hamming);
  w.I32(params_.max_points_per_cell);
  w.U64(cells_.size());
  for (const auto& [key, cell] : cells_) {
    w.I32(key.ix);
    w.I32(key.iy);
    w.U32(static_cast<std::uint32_t>(cell.size()));
    for (const MapPoint& p : cell) {
      w.F64(p.p_W.x());
      w.F64(p.p_W.y());
      w.Bytes(p.descriptor.data(), p.descriptor.size());
      w.F32(p.strength);
      w.U32(p.times_seen);
      w.U32(p.first_frame);
    }
  }
  w.U64(Fnv1a64(bytes.data(), bytes.size()));
  return bytes;
}

GridMap GridMap::Deserialise(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  // The checksum is the last 8 bytes; everything else is read up to them.
  const std::size_t body = bytes.size() >= 8 ? bytes.size() - 8 : 0;
  Reader r(bytes, bytes.size(), source);
  std::array<std::uint8_t, 8> magic{};
  r.Bytes(magic.data(), magic.size(), "magic");
  if (std::memcmp(magic.data(), kMagic.data(), kMagic.size()) != 0) {
    r.Fail("not a boomerang map file (bad magic)");
  }
  const std::uint32_t version = r.U32("version");
  if (version != kFileVersion) {
    r.Fail("version " + std::to_string(version) + ", this build reads version " + std::to_string(kFileVersion));
  }
  GridMapParams params;
  params.cell_size_m = r.F64("header");
  params.merge_radius_m = r.F64("header");
  params.merge_max_hamming = r.I32("header");
  params.max_points_per_cell = r.I32("header");
  const std::uint64_t n_cells = r.U64("header");
  GridMap map = [&] {
    try {
      return GridMap(params);
    } catch (const std::invalid_argument& e) {
      r.Fail(std::string("bad parameters: ") + e.what());
    }
  }();
  for (std::uint64_t c = 0; c < n_cells; ++c) {
    CellKey key;
    key.ix = r.I32("cell header");
    key.iy = r.I32("cell header");
    const std::uint32_t n = r.U32("cell header");
    if (n == 0 || n > static_cast<std::uint32_t>(params.max_points_per_cell)) {
      r.Fail("cell (" + std::to_string(key.ix) + ", " + std::to_string(key.iy) + ") holds " + std::to_string(n) +
             " points, the cap is " + std::to_string(params.max_points_per_cell));
    }
    if (r.left() < static_cast<std::size_t>(n) * kPointBytes) {
      r.Fail("truncated (" + std::to_string(bytes.size()) + " bytes; ends inside the points)");
    }
    if (!map.cells_.empty() && !(std::prev(map.cells_.end())->first < key)) r.Fail("cells out of order");
    std::vector<MapPoint>& cell = map.cells_[key];
    cell.resize(n);
    for (MapPoint& p : cell) {
      p.p_W.x() = r.F64("points");
      p.p_W.y() = r.F64("points");
      r.Bytes(p.descriptor.data(), p.descriptor.size(), "points");
      p.strength = r.F32("points");
      p.times_seen = r.U32("points");
      p.first_frame = r.U32("points");
      if (!(map.KeyOf(p.p_W) == key)) r.Fail("a point lies outside its cell");
    }
    map.points_ += n;
  }
  if (r.pos() != body || bytes.size() < 8) {
    if (r.pos() > body || bytes.size() < 8)
      r.Fail("truncated (" + std::to_string(bytes.size()) + " bytes; no checksum)");
    r.Fail(std::to_string(body - r.pos()) + " unexpected bytes after the last cell");
  }
  const std::uint64_t stored = r.U64("checksum");
  if (stored != Fnv1a64(bytes.data(), body)) r.Fail("checksum mismatch (the file is corrupt)");
  return map;
}

void GridMap::Save(const std::string& path) const {
  const std::vector<std::uint8_t> bytes = Serialise();
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw MapFileError("map file '" + path + "': cannot open for writing");
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw MapFileError("map file '" + path + "': write failed");
}

GridMap GridMap::Load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw MapFileError("map file '" + path + "': cannot open");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return Deserialise(bytes, path);
}

}  // namespace boomerang::nav

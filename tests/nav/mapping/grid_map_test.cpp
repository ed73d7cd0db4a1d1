#include "nav/mapping/grid_map.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace boomerang::nav {
namespace {

std::array<std::uint8_t, 32> Descriptor(std::uint8_t seed) {
  std::array<std::uint8_t, 32> d{};
  std::uint32_t s = 2166136261u ^ seed;
  for (auto& b : d) {
    s = s * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(s >> 24);
  }
  return d;
}

MapPoint Point(double x, double y, std::uint8_t desc_seed, float strength = 1.0f) {
  MapPoint p;
  p.p_W = {x, y};
  p.descriptor = Descriptor(desc_seed);
  p.strength = strength;
  return p;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("boomerang_grid_map_test_" + name)).string();
}

std::vector<std::uint8_t> ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void WriteAll(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

GridMap SampleMap() {
  GridMap map;
  for (int i = 0; i < 300; ++i) {
    MapPoint p = Point(-47.3 + 0.97 * i, 13.1 - 0.61 * i, static_cast<std::uint8_t>(i), 0.5f + 0.01f * i);
    p.first_frame = static_cast<std::uint32_t>(1000 + 7 * i);
    map.Insert(p);
  }
  return map;
}

}  // namespace

TEST_CASE("GridMap puts points in 10 m cells by floor", "[nav][mapping]") {
  GridMap map;
  CHECK(map.KeyOf({0.0, 0.0}) == GridMap::CellKey{0, 0});
  CHECK(map.KeyOf({9.99, 19.99}) == GridMap::CellKey{0, 1});
  CHECK(map.KeyOf({-0.01, -10.0}) == GridMap::CellKey{-1, -1});
  GridMapParams p;
  p.cell_size_m = 2.5;
  CHECK(GridMap(p).KeyOf({5.1, -2.4}) == GridMap::CellKey{2, -1});
  p.cell_size_m = 0.0;
  CHECK_THROWS_AS(GridMap(p), boomerang::ParamError);
}

TEST_CASE("GridMap merges a nearby point with a similar descriptor", "[nav][mapping]") {
  GridMap map;
  REQUIRE(map.Insert(Point(5.0, 5.0, 1, 2.0f)) == GridMap::InsertResult::kAdded);
  MapPoint again = Point(5.6, 5.0, 1, 3.0f);
  again.descriptor[0] ^= 0x0F;  // 4 bits differ: still the same feature
  CHECK(map.Insert(again) == GridMap::InsertResult::kMerged);
  REQUIRE(map.Stats().points == 1);
  const MapPoint& m = map.cells().begin()->second[0];
  CHECK(m.p_W.x() == Approx(5.3));
  CHECK(m.times_seen == 2);
  CHECK(m.strength == 3.0f);

  // A third sighting pulls the mean by a third.
  CHECK(map.Insert(Point(5.9, 5.0, 1)) == GridMap::InsertResult::kMerged);
  CHECK(map.cells().begin()->second[0].p_W.x() == Approx(5.5));
  CHECK(map.cells().begin()->second[0].times_seen == 3);

  // Too far, or another descriptor: a new point.
  CHECK(map.Insert(Point(7.0, 5.0, 1)) == GridMap::InsertResult::kAdded);
  CHECK(map.Insert(Point(5.5, 5.0, 99)) == GridMap::InsertResult::kAdded);
  CHECK(map.Stats().points == 3);
}

TEST_CASE("GridMap merges across a cell border and moves the point with its mean", "[nav][mapping]") {
  GridMap map;
  map.Insert(Point(9.8, 3.0, 7));
  CHECK(map.Insert(Point(10.4, 3.0, 7)) == GridMap::InsertResult::kMerged);
  const msgs::MapStats s = map.Stats();
  CHECK(s.points == 1);
  CHECK(s.cells == 1);
  REQUIRE(map.cells().begin()->first == GridMap::CellKey{1, 0});
  CHECK(map.cells().begin()->second[0].p_W.x() == Approx(10.1));
}

TEST_CASE("GridMap caps a cell, keeping the most seen and strongest", "[nav][mapping]") {
  GridMapParams p;
  p.max_points_per_cell = 4;
  p.merge_radius_m = 0.0;  // no merging: every insert is a new point
  GridMap map(p);
  for (int i = 0; i < 10; ++i) map.Insert(Point(1.0 + 0.5 * i, 1.0, static_cast<std::uint8_t>(i), 1.0f + i));
  REQUIRE(map.Stats().points == 4);
  REQUIRE(map.Stats().cells == 1);
  for (const MapPoint& q : map.cells().begin()->second) CHECK(q.strength >= 7.0f);
  // Weaker than all four: dropped.
  CHECK(map.Insert(Point(2.0, 2.0, 50, 0.5f)) == GridMap::InsertResult::kDropped);
  // Seen often beats strong.
  MapPoint often = Point(3.0, 3.0, 51, 0.1f);
  often.times_seen = 5;
  CHECK(map.Insert(often) == GridMap::InsertResult::kAdded);
  CHECK(map.Stats().points == 4);
  bool found = false;
  for (const MapPoint& q : map.cells().begin()->second) found = found || q.times_seen == 5;
  CHECK(found);
  // Memory stays bounded however many points arrive.
  const std::size_t bytes = map.Stats().bytes;
  for (int i = 0; i < 500; ++i) map.Insert(Point(1.0 + 0.01 * i, 8.0, static_cast<std::uint8_t>(i), 100.0f + i));
  CHECK(map.Stats().points == 4);
  CHECK(map.Stats().bytes == bytes);
}

TEST_CASE("GridMap query returns the points within the radius, in a fixed order", "[nav][mapping]") {
  GridMapParams p;
  p.merge_radius_m = 0.0;
  GridMap map(p);
  for (int ix = -5; ix <= 5; ++ix) {
    for (int iy = -5; iy <= 5; ++iy) map.Insert(Point(7.0 * ix, 7.0 * iy, static_cast<std::uint8_t>(ix * 11 + iy)));
  }
  const Eigen::Vector2d c(3.0, -4.0);
  const std::vector<MapPoint> got = map.Query(c, 15.0);
  std::size_t expected = 0;
  for (const auto& [key, cell] : map.cells()) {
    for (const MapPoint& q : cell) expected += (q.p_W - c).norm() <= 15.0 ? 1 : 0;
  }
  REQUIRE(expected > 4);
  CHECK(got.size() == expected);
  for (const MapPoint& q : got) CHECK((q.p_W - c).norm() <= 15.0);
  // Same query, same order.
  const std::vector<MapPoint> again = map.Query(c, 15.0);
  REQUIRE(again.size() == got.size());
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(again[i].p_W == got[i].p_W);
  CHECK(map.Query({1000.0, 1000.0}, 20.0).empty());
}

TEST_CASE("GridMap file round trip is bit-identical", "[nav][mapping]") {
  const GridMap map = SampleMap();
  const std::string path = TempPath("roundtrip.map");
  map.Save(path);
  const GridMap loaded = GridMap::Load(path);
  CHECK(loaded.Stats().points == map.Stats().points);
  CHECK(loaded.Stats().cells == map.Stats().cells);
  CHECK(loaded.params().cell_size_m == map.params().cell_size_m);
  REQUIRE(loaded.cells().size() == map.cells().size());
  auto a = map.cells().begin();
  for (auto b = loaded.cells().begin(); b != loaded.cells().end(); ++a, ++b) {
    REQUIRE(a->first == b->first);
    REQUIRE(a->second.size() == b->second.size());
    for (std::size_t i = 0; i < a->second.size(); ++i) {
      CHECK(a->second[i].p_W == b->second[i].p_W);
      CHECK(a->second[i].descriptor == b->second[i].descriptor);
      CHECK(a->second[i].strength == b->second[i].strength);
      CHECK(a->second[i].times_seen == b->second[i].times_seen);
      CHECK(a->second[i].first_frame == b->second[i].first_frame);
    }
  }
  const std::string path2 = TempPath("roundtrip2.map");
  loaded.Save(path2);
  CHECK(ReadAll(path) == ReadAll(path2));
  std::remove(path.c_str());
  std::remove(path2.c_str());
}

TEST_CASE("GridMap Load names the file and the fault", "[nav][mapping]") {
  const GridMap map = SampleMap();
  const std::string path = TempPath("good.map");
  map.Save(path);
  const std::vector<std::uint8_t> good = ReadAll(path);
  const std::string bad = TempPath("bad.map");
  using Catch::Matchers::Contains;

  SECTION("truncated anywhere") {
    for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{11}, std::size_t{30}, std::size_t{47},
                          good.size() / 2, good.size() - 9, good.size() - 8, good.size() - 1}) {
      WriteAll(bad, std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)));
      CHECK_THROWS_WITH(GridMap::Load(bad), Contains(bad) && Contains("truncated"));
    }
  }
  SECTION("another version") {
    std::vector<std::uint8_t> v = good;
    v[8] = 1;
    WriteAll(bad, v);
    CHECK_THROWS_WITH(GridMap::Load(bad), Contains(bad) && Contains("version 1") && Contains("reads version 2"));
  }
  SECTION("wrong magic") {
    std::vector<std::uint8_t> v = good;
    v[0] = 'X';
    WriteAll(bad, v);
    CHECK_THROWS_AS(GridMap::Load(bad), MapFileError);
    CHECK_THROWS_WITH(GridMap::Load(bad), Contains(bad) && Contains("magic"));
  }
  SECTION("a flipped bit") {
    std::vector<std::uint8_t> v = good;
    v[v.size() / 2] ^= 0x10;
    WriteAll(bad, v);
    CHECK_THROWS_AS(GridMap::Load(bad), MapFileError);
  }
  SECTION("trailing bytes") {
    std::vector<std::uint8_t> v = good;
    v.push_back(0);
    WriteAll(bad, v);
    CHECK_THROWS_AS(GridMap::Load(bad), MapFileError);
  }
  SECTION("missing") {
    CHECK_THROWS_WITH(GridMap::Load(TempPath("does_not_exist.map")), Contains("does_not_exist.map"));
  }
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

}  // namespace boomerang::nav

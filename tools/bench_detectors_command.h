#pragma once
// `boomerang bench-detectors`: the feature-detector benchmark (docs/detectors.md).
//   boomerang bench-detectors [--world WORLD]... [--detectors LIST] [--out DIR]
//                             [--pair A.png B.png --homography H] [--families LIST] [--quick]
// Renders image pairs with exact homographies over each world (default: the Autzen
// orthophoto when the data pack is found, and the generated world), runs every detector
// (default: all twelve) and writes DIR/table.csv, table.md, pairs.csv, summary.json and
// PNG plots. `--pair` measures an external pair instead (or as well, with --world).
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace boomerang::tools {

struct BenchDetectorsOptions {
  std::vector<std::string> worlds;  // world YAMLs, names in data/worlds/, or orthophotos
  std::string detectors = "all";    // comma-separated, or "all"
  std::string out = "out/detectors";
  std::vector<std::string> pair;  // two image paths
  std::string homography;         // H file for --pair
  std::string families;           // comma-separated family names; empty = all
  bool quick = false;             // two levels per family (tests, a first look)
  int repeats = 1;                // timed detect() calls per image
  double altitude_m = 300.0;      // the reference view's height, m
  std::uint64_t seed = 1;         // the sensor-noise stream
  bool quiet = false;
  std::string command_line;  // recorded in the reports; built from the options when empty
};

// 0 on success; 2 for bad input (unknown detector or family, missing file, bad H, world
// not found); 1 when the renderer fails.
int RunBenchDetectors(const BenchDetectorsOptions& options, std::ostream& out, std::ostream& err);
int RunBenchDetectors(const BenchDetectorsOptions& options);

}  // namespace boomerang::tools

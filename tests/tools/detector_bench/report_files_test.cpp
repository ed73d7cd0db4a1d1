#include "tools/detector_bench/report_files.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "tools/detector_bench/paper_table4.h"
#include "tools/detector_bench/report_plots.h"

namespace boomerang::tools::detector_bench {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// The CSV without its time columns (16, 17), which differ between runs.
std::string WithoutTimes(const std::string& csv) {
  std::string out;
  for (const std::string& line : Lines(csv)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i != 15 && i != 16) out += cells[i] + ";";
    }
    out += "\n";
  }
  return out;
}

cv::Mat Texture(std::uint32_t seed) {
  cv::Mat img(256, 256, CV_8UC1, cv::Scalar(120));
  std::uint32_t s = seed;
  const auto next = [&](int n) {
    s = s * 1664525u + 1013904223u;
    return static_cast<int>((s >> 8) % static_cast<std::uint32_t>(n));
  };
  for (int i = 0; i < 250; ++i) {
    cv::circle(img, {next(256), next(256)}, 2 + next(9), cv::Scalar(next(256)), cv::FILLED);
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  return img;
}

// Two worlds of two families each, from synthetic frames (no renderer needed).
PairSet SyntheticSet() {
  PairSet set;
  const cv::Mat a = Texture(1);
  cv::Mat shifted;
  const cv::Matx23d T(1, 0, 6, 0, 1, -4);
  cv::warpAffine(a, shifted, cv::Mat(T), a.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
  cv::Mat bright;
  a.convertTo(bright, CV_8U, 1.0, 30.0);
  for (const char* world : {"w1", "w2"}) {
    AddExternalPair(a, shifted, cv::Matx33d(1, 0, 6, 0, 1, -4, 0, 0, 1), "shift", set);
    set.pairs.back().world = world;
    set.pairs.back().family = "translation";
    AddExternalPair(a, bright, cv::Matx33d::eye(), "bright", set);
    set.pairs.back().world = world;
    set.pairs.back().family = "brightness";
  }
  return set;
}

}  // namespace

TEST_CASE("Report: table rows, CSV, Markdown in the paper's layout, JSON, plots", "[rig][detector_bench]") {
  const PairSet set = SyntheticSet();
  const std::vector<std::string> names = {"FAST", "GFTT", "SURF", "STAR", "ORB", "HARRIS"};
  const std::vector<DetectorResults> results = RunBench(set, names, BenchParams{}, nullptr);
  const std::vector<TableRow> rows = Aggregate(set, results);
  // Per detector: 4 (world, family) groups, 2 worlds' "all", and the overall "all".
  REQUIRE(rows.size() == names.size() * 7);
  const TableRow* all = FindRow(rows, "FAST", "all", "all");
  REQUIRE(all);
  CHECK(all->pairs == 4);
  CHECK(all->images == 8);
  CHECK(all->tracked_pct > 90.0);
  CHECK(FindRow(rows, "FAST", "w2", "brightness")->pairs == 1);
  CHECK(FindRow(rows, "STAR", "w1", "all")->pairs == 2);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "boomerang_detector_bench_report";
  std::filesystem::create_directories(dir);
  ReportInfo info;
  info.command = "boomerang bench-detectors --test";
  info.worlds = {"w1: synthetic", "w2: synthetic"};
  info.frame_size = cv::Size(256, 256);
  info.machine = "test";
  const std::string csv = (dir / "table.csv").string(), md = (dir / "table.md").string();
  WriteTableCsv(csv, rows);
  WritePairsCsv((dir / "pairs.csv").string(), set, results);
  WriteTableMarkdown(md, rows, info);

  const std::vector<std::string> lines = Lines(Read(csv));
  REQUIRE(lines.size() == rows.size() + 1);
  CHECK(lines[0].rfind("detector,world,family,pairs,images,keypoints,tracked_pct,tracked_chance_pct,drift_px", 0) == 0);
  CHECK(lines[1].rfind("FAST,w1,translation,1,2,", 0) == 0);
  const bool surf_missing = !results[2].available;
  if (surf_missing) {
    for (const std::string& l : lines) {
      if (l.rfind("SURF,", 0) == 0) CHECK(l.find("\"unavailable in this OpenCV build\"") != std::string::npos);
    }
  }
  CHECK(Lines(Read((dir / "pairs.csv").string())).size() == 1 + 4 * (names.size() - (surf_missing ? 1 : 0)));

  // Markdown: the paper's four rows, a 2017 column beside each of its detectors, four
  // bold cells per row (the best four of ours).
  const std::string text = Read(md);
  CHECK(text.find("| Name of values | FAST | 2017 | GFTT | 2017 | SURF | 2017 | STAR | 2017 | ORB | 2017 | HARRIS |") !=
        std::string::npos);
  int paper_rows = 0;
  for (const std::string& l : Lines(text)) {
    for (const char* title : {"| Average number of detected keypoints |", "| Percent of tracked features |",
                              "| Average detection time in ms |", "| Average feature point drift in pixels |"}) {
      if (l.rfind(title, 0) != 0) continue;
      ++paper_rows;
      std::size_t bold = 0;
      for (std::size_t p = l.find("**"); p != std::string::npos; p = l.find("**", p + 2)) ++bold;
      CHECK(bold >= 8);  // four cells (more on a tie), two markers each
      if (surf_missing) CHECK(l.find("unavailable in this OpenCV build") != std::string::npos);
    }
  }
  CHECK(paper_rows == 4);
  CHECK(text.find("| 7807 |") != std::string::npos);    // FAST's 2017 keypoints
  CHECK(text.find("| 0.0187 |") != std::string::npos);  // ORB's 2017 drift
  CHECK(text.find("### Repeatability (%) by family") != std::string::npos);

  // JSON mirrors the rows; plots are written.
  const nlohmann::json j = SummaryJson(set, results, rows, info);
  CHECK(j["table"].size() == rows.size());
  CHECK(j["detectors"].size() == names.size());
  CHECK(j["detectors"][0]["paper_table4"]["keypoints"] == 7807);
  CHECK_FALSE(PlotAgainstLevel((dir / "none.png").string(), set, results, "rotation", PlotMetric::kRepeatability, "x"));
  PlotTimeVsKeypoints((dir / "time.png").string(), rows);
  CHECK(std::filesystem::file_size(dir / "time.png") > 1000);

  // Same inputs, same bytes (times aside).
  const std::vector<DetectorResults> again = RunBench(set, names, BenchParams{}, nullptr);
  const std::string csv2 = (dir / "table2.csv").string();
  WriteTableCsv(csv2, Aggregate(set, again));
  CHECK(WithoutTimes(Read(csv)) == WithoutTimes(Read(csv2)));
  std::filesystem::remove_all(dir);

  CHECK(PaperTable4("ORB")->drift_px == 0.0187);
  CHECK(BestIndices({5, 1, 9, 7, 3, 8}, true) == std::vector<int>{0, 2, 3, 5});
  CHECK(BestIndices({5, 1, 9, 7, 3, 8}, false) == std::vector<int>{0, 1, 3, 4});
  CHECK(BestIndices({100, 90, 100, 100, 100, 100}, true) == std::vector<int>{0, 2, 3, 4, 5});
  CHECK(BestIndices({1, std::nan(""), 2}, true) == std::vector<int>{0, 2});
  CHECK_FALSE(PaperTable4("KAZE"));
  CHECK(Fixed(std::nan(""), 2).empty());
  CHECK(Fixed(-0.0001, 2) == "0.00");
}

}  // namespace boomerang::tools::detector_bench

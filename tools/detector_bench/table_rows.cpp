#include "tools/detector_bench/table_rows.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

namespace boomerang::tools::detector_bench {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

TableRow Fold(const PairSet& set, const DetectorResults& r, const std::string& world, const std::string& family,
              const std::vector<int>& pair_indices) {
  TableRow row;
  row.detector = r.name;
  row.world = world;
  row.family = family;
  row.available = r.available;
  row.descriptor = r.descriptor;
  row.pairs = static_cast<int>(pair_indices.size());
  std::set<int> images;
  for (const int p : pair_indices) {
    images.insert(set.pairs[static_cast<std::size_t>(p)].a);
    images.insert(set.pairs[static_cast<std::size_t>(p)].b);
  }
  row.images = static_cast<int>(images.size());
  if (!r.available) {
    row.note = r.unavailable;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.keypoints = row.tracked_pct = row.chance_pct = row.drift_px = row.time_ms = row.cpu_ms = nan;
    row.repeatability_pct = row.matching_score_pct = nan;
    row.h_acc_1px_pct = row.h_acc_3px_pct = row.h_acc_5px_pct = nan;
    return row;
  }
  std::vector<double> counts, wall, cpu;
  for (const int i : images) {
    const ImageDetection& det = r.images[static_cast<std::size_t>(i)];
    counts.push_back(det.keypoints);
    wall.insert(wall.end(), det.wall_ms.begin(), det.wall_ms.end());
    cpu.insert(cpu.end(), det.cpu_ms.begin(), det.cpu_ms.end());
  }
  row.keypoints = Mean(counts);
  row.time_ms = Median(wall);
  row.cpu_ms = Median(cpu);
  std::vector<double> tracked, chance, drift, rep, ms;
  int acc1 = 0, acc3 = 0, acc5 = 0;
  for (const int p : pair_indices) {
    const PairMetrics& m = r.pairs[static_cast<std::size_t>(p)];
    tracked.push_back(m.tracking.TrackedPercent());
    chance.push_back(m.tracking.chance_pct);
    if (m.tracking.found > 0) drift.push_back(m.tracking.MeanDriftPx());
    rep.push_back(m.repeatability_pct);
    ms.push_back(m.matching.ScorePercent());
    acc1 += m.homography.CorrectAt(1.0);
    acc3 += m.homography.CorrectAt(3.0);
    acc5 += m.homography.CorrectAt(5.0);
  }
  row.tracked_pct = Mean(tracked);
  row.chance_pct = Mean(chance);
  row.drift_px = Mean(drift);
  row.repeatability_pct = Mean(rep);
  row.matching_score_pct = Mean(ms);
  const double n = std::max<std::size_t>(1, pair_indices.size());
  row.h_acc_1px_pct = 100.0 * acc1 / n;
  row.h_acc_3px_pct = 100.0 * acc3 / n;
  row.h_acc_5px_pct = 100.0 * acc5 / n;
  return row;
}

}  // namespace

std::vector<TableRow> Aggregate(const PairSet& set, const std::vector<DetectorResults>& results) {
  // Groups in the order the pairs first show them.
  std::vector<std::pair<std::string, std::string>> groups;
  std::vector<std::string> worlds;
  for (const ImagePair& p : set.pairs) {
    const auto g = std::make_pair(p.world, p.family);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    if (std::find(worlds.begin(), worlds.end(), p.world) == worlds.end()) worlds.push_back(p.world);
  }
  std::vector<TableRow> rows;
  for (const DetectorResults& r : results) {
    const auto select = [&](const std::string& world, const std::string& family) {
      std::vector<int> idx;
      for (std::size_t i = 0; i < set.pairs.size(); ++i) {
        const ImagePair& p = set.pairs[i];
        if ((world == "all" || p.world == world) && (family == "all" || p.family == family)) {
          idx.push_back(static_cast<int>(i));
        }
      }
      return idx;
    };
    for (const auto& [world, family] : groups) rows.push_back(Fold(set, r, world, family, select(world, family)));
    for (const std::string& world : worlds) rows.push_back(Fold(set, r, world, "all", select(world, "all")));
    rows.push_back(Fold(set, r, "all", "all", select("all", "all")));
  }
  return rows;
}

const TableRow* FindRow(const std::vector<TableRow>& rows, const std::string& detector, const std::string& world,
                        const std::string& family) {
  for (const TableRow& r : rows) {
    if (r.detector == detector && r.world == world && r.family == family) return &r;
  }
  return nullptr;
}

std::vector<int> BestIndices(const std::vector<double>& values, bool higher_better, int n) {
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(values.size()); ++i) {
    if (std::isfinite(values[static_cast<std::size_t>(i)])) idx.push_back(i);
  }
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    const double va = values[static_cast<std::size_t>(a)], vb = values[static_cast<std::size_t>(b)];
    return higher_better ? va > vb : va < vb;
  });
  if (static_cast<int>(idx.size()) > n) {
    // Ties with the n-th best are as good as it: all of them stay.
    const double last = values[static_cast<std::size_t>(idx[static_cast<std::size_t>(n - 1)])];
    std::size_t keep = static_cast<std::size_t>(n);
    while (keep < idx.size() && values[static_cast<std::size_t>(idx[keep])] == last) ++keep;
    idx.resize(keep);
  }
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace boomerang::tools::detector_bench

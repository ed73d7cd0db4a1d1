#include "tools/detector_bench/report_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "tools/detector_bench/detector_registry.h"
#include "tools/detector_bench/paper_table4.h"

namespace boomerang::tools::detector_bench {
namespace {

std::ofstream Open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  return out;
}

std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Detector names in the order the rows give them.
std::vector<std::string> Detectors(const std::vector<TableRow>& rows) {
  std::vector<std::string> out;
  for (const TableRow& r : rows) {
    if (std::find(out.begin(), out.end(), r.detector) == out.end()) out.push_back(r.detector);
  }
  return out;
}

// (world, family) groups in row order, excluding the "all" ones unless asked.
std::vector<std::string> Values(const std::vector<TableRow>& rows, bool family, const std::string& world_filter) {
  std::vector<std::string> out;
  for (const TableRow& r : rows) {
    if (family && r.world != world_filter) continue;
    if (!family && r.family != "all") continue;
    const std::string& v = family ? r.family : r.world;
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

struct Metric {
  const char* title;
  std::function<double(const TableRow&)> get;
  int decimals;
  bool higher_better;
};

const std::vector<Metric>& StandardMetrics() {
  static const std::vector<Metric> m = {
      {"keypoints", [](const TableRow& r) { return r.keypoints; }, 0, true},
      {"tracked %", [](const TableRow& r) { return r.tracked_pct; }, 2, true},
      {"by chance %", [](const TableRow& r) { return r.chance_pct; }, 1, false},
      {"drift px", [](const TableRow& r) { return r.drift_px; }, 3, false},
      {"CPU ms", [](const TableRow& r) { return r.cpu_ms; }, 1, false},
      {"wall ms", [](const TableRow& r) { return r.time_ms; }, 1, false},
      {"repeatability %", [](const TableRow& r) { return r.repeatability_pct; }, 1, true},
      {"matching score %", [](const TableRow& r) { return r.matching_score_pct; }, 1, true},
      {"H acc. 1 px %", [](const TableRow& r) { return r.h_acc_1px_pct; }, 0, true},
      {"H acc. 3 px %", [](const TableRow& r) { return r.h_acc_3px_pct; }, 0, true},
      {"H acc. 5 px %", [](const TableRow& r) { return r.h_acc_5px_pct; }, 0, true},
  };
  return m;
}

std::string Cell(double v, int decimals, bool bold) {
  const std::string s = Fixed(v, decimals);
  if (s.empty()) return "–";
  return bold ? "**" + s + "**" : s;
}

constexpr const char* kUnavailableCell = "unavailable in this OpenCV build";

}  // namespace

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // -0.000 prints the same as 0.000
    bool zero = true;
    for (const char c : s.substr(1)) zero = zero && (c == '0' || c == '.');
    if (zero) s = s.substr(1);
  }
  return s;
}

void WriteTableCsv(const std::string& path, const std::vector<TableRow>& rows) {
  std::ofstream out = Open(path);
  // Deterministic columns first; the times (which differ between runs) last but the note.
  out << "detector,world,family,pairs,images,keypoints,tracked_pct,tracked_chance_pct,drift_px,repeatability_pct,"
         "matching_score_pct,h_acc_1px_pct,h_acc_3px_pct,h_acc_5px_pct,descriptor,time_ms,cpu_ms,note\n";
  for (const TableRow& r : rows) {
    out << r.detector << "," << r.world << "," << r.family << "," << r.pairs << "," << r.images << ","
        << Fixed(r.keypoints, 1) << "," << Fixed(r.tracked_pct, 3) << "," << Fixed(r.chance_pct, 3) << ","
        << Fixed(r.drift_px, 4) << "," << Fixed(r.repeatability_pct, 3) << "," << Fixed(r.matching_score_pct, 3) << ","
        << Fixed(r.h_acc_1px_pct, 1) << "," << Fixed(r.h_acc_3px_pct, 1) << "," << Fixed(r.h_acc_5px_pct, 1) << ","
        << Quote(r.descriptor) << "," << Fixed(r.time_ms, 3) << "," << Fixed(r.cpu_ms, 3) << "," << Quote(r.note)
        << "\n";
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

void WritePairsCsv(const std::string& path, const PairSet& set, const std::vector<DetectorResults>& results) {
  std::ofstream out = Open(path);
  out << "detector,world,family,condition,value,keypoints_a,keypoints_b,eligible,found,tracked_pct,"
         "tracked_chance_pct,drift_px,"
         "common_a,common_b,correspondences,repeatability_pct,ms_common_a,ms_common_b,descriptor_matches,"
         "correct_matches,matching_score_pct,h_matches,h_inliers,corner_error_px,time_a_ms,time_b_ms\n";
  for (const DetectorResults& r : results) {
    if (!r.available) continue;
    for (const PairMetrics& m : r.pairs) {
      const ImagePair& p = set.pairs[static_cast<std::size_t>(m.pair)];
      const auto median_ms = [&](int image) {
        std::vector<double> v = r.images[static_cast<std::size_t>(image)].wall_ms;
        std::sort(v.begin(), v.end());
        return v.empty() ? std::nan("") : v[v.size() / 2];
      };
      out << r.name << "," << p.world << "," << p.family << "," << Quote(p.condition) << "," << Fixed(p.value, 4) << ","
          << m.keypoints_a << "," << m.keypoints_b << "," << m.tracking.eligible << "," << m.tracking.found << ","
          << Fixed(m.tracking.TrackedPercent(), 3) << "," << Fixed(m.tracking.chance_pct, 3) << ","
          << Fixed(m.tracking.MeanDriftPx(), 4) << "," << m.common_a << "," << m.common_b << "," << m.correspondences
          << "," << Fixed(m.repeatability_pct, 3) << "," << m.matching.common_a << "," << m.matching.common_b << ","
          << m.matching.matches << "," << m.matching.correct << "," << Fixed(m.matching.ScorePercent(), 3) << ","
          << m.homography.matches << "," << m.homography.inliers << "," << Fixed(m.homography.corner_error_px, 4) << ","
          << Fixed(median_ms(p.a), 3) << "," << Fixed(median_ms(p.b), 3) << "\n";
    }
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

void WriteTableMarkdown(const std::string& path, const std::vector<TableRow>& rows, const ReportInfo& info) {
  std::ofstream out = Open(path);
  const std::vector<std::string> detectors = Detectors(rows);
  const std::vector<std::string> worlds = Values(rows, false, "");
  std::vector<const TableRow*> all;
  for (const std::string& d : detectors) all.push_back(FindRow(rows, d, "all", "all"));
  int pairs = all.empty() || !all.front() ? 0 : all.front()->pairs;
  int images = all.empty() || !all.front() ? 0 : all.front()->images;

  out << "# Detector benchmark\n\n";
  out << "`" << info.command << "`\n\n";
  out << pairs << " image pairs (" << images << " frames of " << info.frame_size.width << " x "
      << info.frame_size.height << " px) over:\n\n";
  for (const std::string& w : info.worlds) out << "- " << w << "\n";
  out << "\nMachine: " << info.machine << ". Run time " << Fixed(info.run_seconds, 0) << " s.\n\n";

  // The paper's layout: the four metrics as rows, the detectors as columns, the 2017
  // figure in a column beside ours for the seven detectors of its table.
  out << "## Table 4, reproduced (all pairs)\n\n";
  out << "Ours over every pair of every family and world; **bold**: the best four of ours in each row "
         "(most keypoints, most tracked, least time, least drift). Time: the median CPU time of the detecting "
         "thread per detect() call (wall-clock times, which another load on the machine inflates, are in the "
         "next table and the CSV). The columns marked 2017 are the paper's own figures (its text does not "
         "preserve its bold).\n\n";
  struct PaperMetric {
    const char* title;
    std::function<double(const TableRow&)> ours;
    std::function<double(const PaperFigures&)> paper;
    int decimals;
    bool higher_better;
  };
  const std::vector<PaperMetric> paper_metrics = {
      {"Average number of detected keypoints", [](const TableRow& r) { return r.keypoints; },
       [](const PaperFigures& p) { return p.keypoints; }, 0, true},
      {"Percent of tracked features", [](const TableRow& r) { return r.tracked_pct; },
       [](const PaperFigures& p) { return p.tracked_pct; }, 2, true},
      {"Average detection time in ms", [](const TableRow& r) { return r.cpu_ms; },
       [](const PaperFigures& p) { return p.time_ms; }, 1, false},
      {"Average feature point drift in pixels", [](const TableRow& r) { return r.drift_px; },
       [](const PaperFigures& p) { return p.drift_px; }, 3, false},
  };
  out << "| Name of values |";
  for (const std::string& d : detectors) out << " " << d << " |" << (PaperTable4(d) ? " 2017 |" : "");
  out << "\n|---|";
  for (const std::string& d : detectors) out << "---:|" << (PaperTable4(d) ? "---:|" : "");
  out << "\n";
  for (const PaperMetric& m : paper_metrics) {
    std::vector<double> values;
    for (const TableRow* r : all) values.push_back(r && r->available ? m.ours(*r) : std::nan(""));
    const std::vector<int> best = BestIndices(values, m.higher_better);
    out << "| " << m.title << " |";
    for (std::size_t i = 0; i < detectors.size(); ++i) {
      const bool bold = std::find(best.begin(), best.end(), static_cast<int>(i)) != best.end();
      if (all[i] && !all[i]->available) {
        out << " " << kUnavailableCell << " |";
      } else {
        out << " " << Cell(values[i], m.decimals, bold) << " |";
      }
      // The paper's drifts have up to four decimals.
      const int paper_decimals = m.decimals + (m.decimals == 3 ? 1 : 0);
      if (const auto p = PaperTable4(detectors[i])) out << " " << Fixed(m.paper(*p), paper_decimals) << " |";
    }
    out << "\n";
  }

  // The standard protocol over everything.
  out << "\n## All metrics, all pairs\n\n";
  out << "Tracked: found again within " << Fixed(info.params.tracking.epsilon_px, 1)
      << " px of the true position, one to one; by chance: the rate a random position would get at the "
         "detector's keypoint density (so tracked % well above it is real). Repeatability and matching score: "
         "overlap error <= "
      << Fixed(100.0 * info.params.repeatability.max_overlap_error, 0) << " % (regions normalised to "
      << Fixed(info.params.repeatability.normalised_radius_px, 0)
      << " px), one to one. H acc.: percent of pairs whose RANSAC homography from mutual nearest-neighbour "
         "matches puts the four corners within 1 / 3 / 5 px on average. Times: median over every detect() call, "
         "OpenCV on one thread; CPU: the thread's CPU time, wall: the clock. **Bold**: best four per column.\n\n";
  out << "| detector |";
  for (const Metric& m : StandardMetrics()) out << " " << m.title << " |";
  out << " descriptor |\n|---|";
  for (std::size_t i = 0; i < StandardMetrics().size(); ++i) out << "---:|";
  out << "---|\n";
  std::vector<std::vector<int>> best_cols;
  for (const Metric& m : StandardMetrics()) {
    std::vector<double> values;
    for (const TableRow* r : all) values.push_back(r && r->available ? m.get(*r) : std::nan(""));
    best_cols.push_back(BestIndices(values, m.higher_better));
  }
  for (std::size_t i = 0; i < detectors.size(); ++i) {
    out << "| " << detectors[i] << " |";
    if (all[i] && !all[i]->available) {
      for (std::size_t k = 0; k < StandardMetrics().size(); ++k) {
        out << " " << (k == 0 ? kUnavailableCell : "–") << " |";
      }
      out << " – |\n";
      continue;
    }
    for (std::size_t k = 0; k < StandardMetrics().size(); ++k) {
      const bool bold = std::find(best_cols[k].begin(), best_cols[k].end(), static_cast<int>(i)) != best_cols[k].end();
      out << " " << Cell(all[i] ? StandardMetrics()[k].get(*all[i]) : std::nan(""), StandardMetrics()[k].decimals, bold)
          << " |";
    }
    out << " " << (all[i] ? all[i]->descriptor : "") << " |\n";
  }

  // By family (all worlds) and by world: one table per metric.
  const auto by = [&](const char* title, const std::function<double(const TableRow&)>& get, int decimals,
                      bool higher_better) {
    out << "\n### " << title << " by family\n\n";
    std::vector<std::string> families;
    for (const std::string& w : worlds) {
      if (w == "all") continue;
      for (const std::string& f : Values(rows, true, w)) {
        if (f != "all" && std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
      }
    }
    std::vector<std::string> world_cols;
    for (const std::string& w : worlds) {
      if (w != "all") world_cols.push_back(w);
    }
    out << "| detector |";
    for (const std::string& f : families) out << " " << f << " |";
    for (const std::string& w : world_cols) out << " " << w << " (all) |";
    out << "\n|---|";
    for (std::size_t k = 0; k < families.size() + world_cols.size(); ++k) out << "---:|";
    out << "\n";
    // Family columns average the worlds: the mean over worlds of each world's row.
    std::vector<std::vector<double>> cols;
    for (const std::string& f : families) {
      std::vector<double> col;
      for (const std::string& d : detectors) {
        double sum = 0.0;
        int n = 0;
        for (const std::string& w : world_cols) {
          const TableRow* r = FindRow(rows, d, w, f);
          if (r && r->available && std::isfinite(get(*r))) {
            sum += get(*r);
            ++n;
          }
        }
        col.push_back(n > 0 ? sum / n : std::nan(""));
      }
      cols.push_back(col);
    }
    for (const std::string& w : world_cols) {
      std::vector<double> col;
      for (const std::string& d : detectors) {
        const TableRow* r = FindRow(rows, d, w, "all");
        col.push_back(r && r->available ? get(*r) : std::nan(""));
      }
      cols.push_back(col);
    }
    std::vector<std::vector<int>> best;
    for (const auto& col : cols) best.push_back(BestIndices(col, higher_better));
    for (std::size_t i = 0; i < detectors.size(); ++i) {
      out << "| " << detectors[i] << " |";
      const TableRow* any = FindRow(rows, detectors[i], "all", "all");
      for (std::size_t k = 0; k < cols.size(); ++k) {
        if (any && !any->available) {
          out << " – |";
          continue;
        }
        const bool bold = std::find(best[k].begin(), best[k].end(), static_cast<int>(i)) != best[k].end();
        out << " " << Cell(cols[k][i], decimals, bold) << " |";
      }
      out << "\n";
    }
  };
  out << "\n## By family and by world\n\nFamily columns: the mean over the worlds; world columns: every family of "
         "that world. **Bold**: best four per column.\n";
  by(
      "Repeatability (%)", [](const TableRow& r) { return r.repeatability_pct; }, 1, true);
  by(
      "Tracked features (%)", [](const TableRow& r) { return r.tracked_pct; }, 1, true);
  by(
      "Drift (px)", [](const TableRow& r) { return r.drift_px; }, 3, false);
  by(
      "Matching score (%)", [](const TableRow& r) { return r.matching_score_pct; }, 1, true);
  by(
      "Homography accuracy at 3 px (% of pairs)", [](const TableRow& r) { return r.h_acc_3px_pct; }, 0, true);
  by(
      "Keypoints", [](const TableRow& r) { return r.keypoints; }, 0, true);

  bool any_unavailable = false;
  for (const TableRow* r : all) any_unavailable = any_unavailable || (r && !r->available);
  if (any_unavailable) {
    out << "\n## Unavailable\n\n";
    for (const TableRow* r : all) {
      if (r && !r->available) out << "- " << r->detector << ": " << r->note << "\n";
    }
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

nlohmann::json SummaryJson(const PairSet& set, const std::vector<DetectorResults>& results,
                           const std::vector<TableRow>& rows, const ReportInfo& info) {
  using nlohmann::json;
  json j;
  j["command"] = info.command;
  j["frame_size"] = {info.frame_size.width, info.frame_size.height};
  j["worlds"] = info.worlds;
  j["machine"] = info.machine;
  j["run_seconds"] = info.run_seconds;
  j["pairs"] = set.pairs.size();
  j["images"] = set.images.size();
  j["params"] = {{"tracking_epsilon_px", info.params.tracking.epsilon_px},
                 {"max_overlap_error", info.params.repeatability.max_overlap_error},
                 {"normalised_radius_px", info.params.repeatability.normalised_radius_px},
                 {"ransac_threshold_px", info.params.homography.ransac_threshold_px},
                 {"ransac_iterations", info.params.homography.ransac_iterations},
                 {"time_repeats", info.params.time_repeats}};
  json detectors = json::array();
  for (const DetectorResults& r : results) {
    json d = {{"name", r.name},
              {"available", r.available},
              {"descriptor", r.descriptor},
              {"in_paper_table4", InPaperTable(r.name)}};
    if (!r.available) d["note"] = r.unavailable;
    if (const auto p = PaperTable4(r.name)) {
      d["paper_table4"] = {{"keypoints", p->keypoints},
                           {"tracked_pct", p->tracked_pct},
                           {"time_ms", p->time_ms},
                           {"drift_px", p->drift_px}};
    }
    detectors.push_back(d);
  }
  j["detectors"] = detectors;
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json table = json::array();
  for (const TableRow& r : rows) {
    json row = {{"detector", r.detector},
                {"world", r.world},
                {"family", r.family},
                {"available", r.available},
                {"pairs", r.pairs},
                {"images", r.images},
                {"keypoints", num(r.keypoints)},
                {"tracked_pct", num(r.tracked_pct)},
                {"tracked_chance_pct", num(r.chance_pct)},
                {"drift_px", num(r.drift_px)},
                {"time_ms", num(r.time_ms)},
                {"cpu_ms", num(r.cpu_ms)},
                {"repeatability_pct", num(r.repeatability_pct)},
                {"matching_score_pct", num(r.matching_score_pct)},
                {"h_acc_1px_pct", num(r.h_acc_1px_pct)},
                {"h_acc_3px_pct", num(r.h_acc_3px_pct)},
                {"h_acc_5px_pct", num(r.h_acc_5px_pct)}};
    if (!r.note.empty()) row["note"] = r.note;
    table.push_back(row);
  }
  j["table"] = table;
  return j;
}

}  // namespace boomerang::tools::detector_bench

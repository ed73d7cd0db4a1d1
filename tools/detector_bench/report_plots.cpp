#include "tools/detector_bench/report_plots.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "rig/plot_axes.h"

namespace boomerang::tools::detector_bench {
namespace {

// Twelve distinguishable colours (BGR), one per detector in table order.
cv::Scalar Colour(std::size_t i) {
  static const cv::Scalar colours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                                       {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                                       {34, 189, 188},  {207, 190, 23}, {0, 0, 0},       {120, 200, 255}};
  return colours[i % (sizeof(colours) / sizeof(colours[0]))];
}

void Write(const std::string& path, const cv::Mat& canvas) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, canvas);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace

bool PlotAgainstLevel(const std::string& path, const PairSet& set, const std::vector<DetectorResults>& results,
                      const std::string& family, PlotMetric metric, const std::string& x_label) {
  bool any = false;
  double x_min = 1e300, x_max = -1e300;
  for (const ImagePair& p : set.pairs) {
    if (p.family != family) continue;
    any = true;
    x_min = std::min(x_min, p.value);
    x_max = std::max(x_max, p.value);
  }
  if (!any) return false;
  cv::Mat canvas(560, 900, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = x_min, hi = x_max;
  rig::PlotAxes::Pad(lo, hi, 0.03, 1e-3);
  if (x_min >= 0.0 && lo < 0.0) lo = 0.0;  // no "-0" tick for a family that starts at 0
  rig::PlotAxes axes(canvas, cv::Rect(0, 0, 720, 560), lo, hi, 0.0, 100.0);
  const std::string what = metric == PlotMetric::kRepeatability ? "repeatability" : "tracked features";
  axes.DrawFrame(what + " vs " + family + " (mean over worlds)", x_label, "%");
  int legend_y = 40;
  for (std::size_t d = 0; d < results.size(); ++d) {
    const DetectorResults& r = results[d];
    if (!r.available) continue;
    // Level -> (sum, count) over worlds; std::map: ascending levels.
    std::map<double, std::pair<double, int>> at;
    for (const PairMetrics& m : r.pairs) {
      const ImagePair& p = set.pairs[static_cast<std::size_t>(m.pair)];
      if (p.family != family) continue;
      const double v = metric == PlotMetric::kRepeatability ? m.repeatability_pct : m.tracking.TrackedPercent();
      at[p.value].first += v;
      at[p.value].second += 1;
    }
    std::vector<cv::Point2d> line;
    for (const auto& [x, sum] : at) line.emplace_back(x, sum.first / sum.second);
    axes.Polyline(line, Colour(d), 2);
    for (const cv::Point2d& q : line) axes.Marker(q.x, q.y, Colour(d), cv::MARKER_SQUARE, 5);
    // Legend to the right of the axes.
    cv::line(canvas, {730, legend_y - 4}, {755, legend_y - 4}, Colour(d), 2);
    cv::putText(canvas, r.name, {762, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1,
                cv::LINE_AA);
    legend_y += 20;
  }
  Write(path, canvas);
  return true;
}

void PlotTimeVsKeypoints(const std::string& path, const std::vector<TableRow>& rows) {
  // One point per detector; colours by the detector's place in the table, as the other plots.
  std::vector<std::pair<std::size_t, const TableRow*>> pts;
  std::size_t place = 0;
  for (const TableRow& r : rows) {
    if (r.world != "all" || r.family != "all") continue;
    if (r.available && r.keypoints > 0.0 && r.cpu_ms > 0.0) pts.emplace_back(place, &r);
    ++place;
  }
  cv::Mat canvas(560, 800, CV_8UC3, cv::Scalar(255, 255, 255));
  double x0 = 1.0, x1 = 4.0, y0 = 0.0, y1 = 3.0;
  if (!pts.empty()) {
    x0 = y0 = 1e300;
    x1 = y1 = -1e300;
    for (const auto& [i, r] : pts) {
      x0 = std::min(x0, std::log10(r->keypoints));
      x1 = std::max(x1, std::log10(r->keypoints));
      y0 = std::min(y0, std::log10(r->cpu_ms));
      y1 = std::max(y1, std::log10(r->cpu_ms));
    }
  }
  rig::PlotAxes::Pad(x0, x1, 0.08, 0.5);
  rig::PlotAxes::Pad(y0, y1, 0.08, 0.5);
  rig::PlotAxes axes(canvas, cv::Rect(0, 0, 800, 560), x0, x1, y0, y1);
  axes.DrawFrame("detection time vs keypoints, all pairs", "log10 of the mean keypoints per frame", "lg CPU ms");
  for (const auto& [i, r] : pts) {
    const double x = std::log10(r->keypoints), y = std::log10(r->cpu_ms);
    axes.Marker(x, y, Colour(i), cv::MARKER_DIAMOND, 12);
    const cv::Point2d p = axes.ToPixel(x, y);
    cv::putText(canvas, r->detector, {static_cast<int>(p.x) + 8, static_cast<int>(p.y) - 6}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  Write(path, canvas);
}

}  // namespace boomerang::tools::detector_bench

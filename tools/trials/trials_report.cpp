#include "tools/trials/trials_report.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <utility>

#include "render/orthophoto.h"
#include "rig/plot_axes.h"
#include "tools/trials/quantile.h"

namespace boomerang::tools::trials {

namespace {

// Colours (BGR).
const cv::Scalar kSuccess(30, 170, 30);   // green
const cv::Scalar kFailure(30, 30, 220);   // red
const cv::Scalar kCdf(180, 90, 20);       // blue
const cv::Scalar kRadius(20, 130, 240);   // orange: the success radius
const cv::Scalar kCep50(100, 100, 100);   // grey
const cv::Scalar kR95(120, 40, 120);      // plum
const cv::Scalar kGpsLost(160, 30, 160);  // purple
const cv::Scalar kHome(0, 0, 0);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kWhite(255, 255, 255);

constexpr int kWidth = 1600;
constexpr int kHeight = 1200;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// The orthophoto is washed towards white by this much so the tracks stand out on it.
constexpr double kPhotoWeight = 0.6;

// Panel areas (2x2, reading order) and the caption lines under each.
const cv::Rect kPanelArea[4] = {{0, 60, 800, 540}, {800, 60, 800, 540}, {0, 650, 800, 510}, {800, 650, 800, 510}};
const int kCaptionY[2] = {620, 1178};

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// The inner plotting rectangle PlotAxes uses for `area`, read back through its public
// mapping (a probe with unpadded unit bounds), so it follows PlotAxes's margins.
cv::Rect InnerRect(cv::Mat& canvas, const cv::Rect& area) {
  const rig::PlotAxes probe(canvas, area, 0.0, 1.0, 0.0, 1.0);
  const cv::Point2d tl = probe.ToPixel(0.0, 1.0), br = probe.ToPixel(1.0, 0.0);
  const cv::Point a(static_cast<int>(std::lround(tl.x)), static_cast<int>(std::lround(tl.y)));
  const cv::Point b(static_cast<int>(std::lround(br.x)), static_cast<int>(std::lround(br.y)));
  return {a, b};
}

cv::Point Round(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

bool Inside(const cv::Rect& r, const cv::Point2d& p) {
  return p.x >= r.x && p.x <= r.x + r.width - 1 && p.y >= r.y && p.y <= r.y + r.height - 1;
}

// Where a data point is drawn: where it is when it falls on the plot or within a marker's
// reach of it (a zero error sits on the axis), else pushed onto the border.
cv::Point Place(const cv::Rect& r, const cv::Point2d& p) {
  constexpr double kSlack = 3.0;
  const double x_lo = r.x, x_hi = r.x + r.width - 1, y_lo = r.y, y_hi = r.y + r.height - 1;
  if (p.x >= x_lo - kSlack && p.x <= x_hi + kSlack && p.y >= y_lo - kSlack && p.y <= y_hi + kSlack) return Round(p);
  return Round({std::clamp(p.x, x_lo, x_hi), std::clamp(p.y, y_lo, y_hi)});
}

// A success dot or a failure cross.
void DrawOutcome(cv::Mat& canvas, const cv::Point& p, bool success) {
  if (success) {
    cv::circle(canvas, p, 3, kSuccess, cv::FILLED, cv::LINE_AA);
  } else {
    cv::drawMarker(canvas, p, kFailure, cv::MARKER_TILTED_CROSS, 9, 2, cv::LINE_AA);
  }
}

// A vertical (or horizontal) reference line across the plot, labelled at its end.
void VerticalLine(cv::Mat& canvas, const cv::Rect& inner, const rig::PlotAxes& axes, double x, const cv::Scalar& color,
                  const std::string& label, int label_row) {
  const cv::Point2d p = axes.ToPixel(x, 0.0);
  if (!Inside(inner, {p.x, static_cast<double>(inner.y)})) return;
  const int u = static_cast<int>(std::lround(p.x));
  cv::line(canvas, {u, inner.y + 1}, {u, inner.y + inner.height - 2}, color, 1, cv::LINE_AA);
  cv::putText(canvas, label, {u + 4, inner.y + inner.height - 12 - 16 * label_row}, kFont, 0.42, color, 1, cv::LINE_AA);
}

void HorizontalLine(cv::Mat& canvas, const cv::Rect& inner, const rig::PlotAxes& axes, double y,
                    const cv::Scalar& color, const std::string& label) {
  const cv::Point2d p = axes.ToPixel(0.0, y);
  if (!Inside(inner, {static_cast<double>(inner.x), p.y})) return;
  const int v = static_cast<int>(std::lround(p.y));
  cv::line(canvas, {inner.x + 1, v}, {inner.x + inner.width - 2, v}, color, 1, cv::LINE_AA);
  int baseline = 0;
  const int width = cv::getTextSize(label, kFont, 0.42, 1, &baseline).width;
  cv::putText(canvas, label, {inner.x + inner.width - 8 - width, v - 5}, kFont, 0.42, color, 1, cv::LINE_AA);
}

void Caption(cv::Mat& canvas, int panel, const std::string& text) {
  cv::putText(canvas, text, {kPanelArea[panel].x + 20, kCaptionY[panel / 2]}, kFont, 0.45, kInk, 1, cv::LINE_AA);
}

void Centred(cv::Mat& canvas, const cv::Rect& r, const std::string& text, double scale) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::putText(canvas, text, {r.x + (r.width - s.width) / 2, r.y + (r.height + s.height) / 2}, kFont, scale, kInk, 1,
              cv::LINE_AA);
}

// A legend on a white box (it may sit on the orthophoto).
void BoxedLegend(cv::Mat& canvas, const cv::Rect& inner, rig::PlotAxes& axes,
                 const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  int width = 0;
  for (const auto& [text, color] : entries) {
    int baseline = 0;
    width = std::max(width, cv::getTextSize(text, kFont, 0.4, 1, &baseline).width);
  }
  const cv::Rect box(inner.x + 4, inner.y + 3, std::min(width + 42, inner.width - 8),
                     std::min(16 * static_cast<int>(entries.size()) + 6, inner.height - 6));
  cv::rectangle(canvas, box, kWhite, cv::FILLED);
  cv::rectangle(canvas, box, cv::Scalar(200, 200, 200));
  axes.Legend(entries);
}

// The orthophoto under the tracks: the part the plot shows, downsampled (area-averaged)
// to about the plot's scale, then mapped into the plotting rectangle and washed towards white.
void DrawOrthophoto(cv::Mat& canvas, const cv::Rect& inner, const rig::PlotAxes& axes,
                    const render::Orthophoto& ortho) {
  // Plot pixel -> canvas -> world -> orthophoto pixel, as 3x3 homogeneous matrices.
  const cv::Point2d o = axes.ToPixel(0.0, 0.0), ex = axes.ToPixel(1.0, 0.0), ey = axes.ToPixel(0.0, 1.0);
  Eigen::Matrix3d world_to_canvas = Eigen::Matrix3d::Identity();
  world_to_canvas << ex.x - o.x, ey.x - o.x, o.x, ex.y - o.y, ey.y - o.y, o.y, 0, 0, 1;
  Eigen::Matrix3d roi_to_canvas = Eigen::Matrix3d::Identity();
  roi_to_canvas(0, 2) = inner.x;
  roi_to_canvas(1, 2) = inner.y;
  Eigen::Matrix3d world_to_photo = Eigen::Matrix3d::Identity();
  world_to_photo.topRows<2>() = ortho.WorldToPixelAffine();
  const Eigen::Matrix3d roi_to_photo = world_to_photo * world_to_canvas.inverse() * roi_to_canvas;

  // The photo pixels the plot covers (corners of the plot), cropped to the image.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  const Eigen::Vector3d corners[4] = {{0.0, 0.0, 1.0},
                                      {static_cast<double>(inner.width), 0.0, 1.0},
                                      {0.0, static_cast<double>(inner.height), 1.0},
                                      {static_cast<double>(inner.width), static_cast<double>(inner.height), 1.0}};
  for (const Eigen::Vector3d& c : corners) {
    const Eigen::Vector3d p = roi_to_photo * c;
    u0 = std::min(u0, p.x());
    u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y());
    v1 = std::max(v1, p.y());
  }
  // (Clamped first: a flyaway's panel may span more photo pixels than an int holds.)
  const auto to_int = [](double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); };
  const cv::Rect want(cv::Point(to_int(std::floor(u0)) - 2, to_int(std::floor(v0)) - 2),
                      cv::Point(to_int(std::ceil(u1)) + 3, to_int(std::ceil(v1)) + 3));
  const cv::Rect crop = want & cv::Rect(0, 0, ortho.width(), ortho.height());
  if (crop.area() <= 0) return;  // the tracks are all off the photo

  // Photo pixels per plot pixel; area-average down to ~1 when the photo is finer.
  const double photo_per_plot = std::sqrt(std::abs(roi_to_photo.topLeftCorner<2, 2>().determinant()));
  cv::Mat source = ortho.image()(crop);
  double fx = 1.0, fy = 1.0;
  if (photo_per_plot > 1.0) {
    const cv::Size small(std::max(1, static_cast<int>(std::lround(crop.width / photo_per_plot))),
                         std::max(1, static_cast<int>(std::lround(crop.height / photo_per_plot))));
    cv::Mat resized;
    cv::resize(source, resized, small, 0, 0, cv::INTER_AREA);
    fx = static_cast<double>(small.width) / crop.width;
    fy = static_cast<double>(small.height) / crop.height;
    source = resized;
  }
  // Photo pixel -> pixel of `source` (crop offset, then the resize; pixel centres kept).
  Eigen::Matrix3d photo_to_source = Eigen::Matrix3d::Identity();
  photo_to_source << fx, 0, (0.5 - crop.x) * fx - 0.5, 0, fy, (0.5 - crop.y) * fy - 0.5, 0, 0, 1;
  const Eigen::Matrix3d m = photo_to_source * roi_to_photo;
  const cv::Mat map = (cv::Mat_<double>(2, 3) << m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2));

  cv::Mat roi = canvas(inner);
  cv::Mat warped;
  cv::warpAffine(source, warped, map, inner.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 kWhite);
  warped.convertTo(roi, -1, kPhotoWeight, 255.0 * (1.0 - kPhotoWeight));
}

// Panel 1: every true track in the world frame, over the orthophoto when there is one.
void DrawTracks(cv::Mat& canvas, const TrialsReportInput& in) {
  const cv::Rect area = kPanelArea[0];
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const auto grow = [&](const Eigen::Vector2d& p) {
    if (!Finite(p)) return;
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  };
  for (const TrialsReportTrial& t : in.trials) {
    grow(t.home_W);
    for (const Eigen::Vector2d& p : t.track_W) grow(p);
    if (t.gps_lost_H) grow(t.home_W + *t.gps_lost_H);
  }
  if (x0 > x1) x0 = x1 = y0 = y1 = 0.0;  // nothing finite to fit
  rig::PlotAxes::Pad(x0, x1, 0.05, 20.0);
  rig::PlotAxes::Pad(y0, y1, 0.05, 20.0);
  rig::PlotAxes axes(canvas, area, x0, x1, y0, y1, true);
  const cv::Rect inner = InnerRect(canvas, area);

  std::string world_note = "no shared world: tracks on white";
  if (in.shared_world && in.shared_world->type == render::WorldParams::Type::kOrthophoto) {
    try {
      const auto ortho = render::Orthophoto::Load(in.shared_world->orthophoto, in.shared_world->base_dir);
      DrawOrthophoto(canvas, inner, axes, *ortho);
      world_note = "over " + in.shared_world->orthophoto.image + Format(" (%.2f m/px)", ortho->metres_per_pixel());
    } catch (const std::exception& e) {
      // The picture still shows the tracks; the caption says why the map is missing.
      world_note = std::string("orthophoto not drawn: ") + e.what();
    }
  } else if (in.shared_world) {
    world_note = "generated world: tracks on white";
  }
  axes.DrawFrame("true tracks, world frame (x east, y north)", "x [m]", "y [m]");

  int successes = 0, failures = 0, lost = 0;
  const int thickness = in.trials.size() > 50 ? 1 : 2;  // many tracks: thin lines stay readable
  for (const bool success : {true, false}) {            // failures drawn last, on top
    for (const TrialsReportTrial& t : in.trials) {
      if (t.success != success) continue;
      (success ? successes : failures) += 1;
      const cv::Scalar& color = success ? kSuccess : kFailure;
      std::vector<cv::Point2d> run;  // a track split at non-finite samples
      for (std::size_t i = 0; i <= t.track_W.size(); ++i) {
        if (i < t.track_W.size() && Finite(t.track_W[i])) {
          run.emplace_back(t.track_W[i].x(), t.track_W[i].y());
          continue;
        }
        axes.Polyline(run, color, thickness);
        run.clear();
      }
    }
  }
  std::set<std::pair<double, double>> homes;  // ordered: drawn once each, in a fixed order
  for (const TrialsReportTrial& t : in.trials) {
    if (Finite(t.home_W)) homes.emplace(t.home_W.x(), t.home_W.y());
    if (t.gps_lost_H && Finite(t.home_W + *t.gps_lost_H)) {
      const Eigen::Vector2d p = t.home_W + *t.gps_lost_H;
      axes.Marker(p.x(), p.y(), kGpsLost, cv::MARKER_DIAMOND, 9);
      ++lost;
    }
  }
  for (const auto& [x, y] : homes) axes.Marker(x, y, kHome, cv::MARKER_TRIANGLE_UP, 14);
  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"success (" + std::to_string(successes) + ")", kSuccess},
                                                            {"failure (" + std::to_string(failures) + ")", kFailure}};
  if (lost > 0) legend.emplace_back("GPS lost (diamond)", kGpsLost);
  legend.emplace_back("home (triangle)", kHome);
  BoxedLegend(canvas, inner, axes, legend);
  Caption(canvas, 0, world_note);
}

// Panel 2: landing points around home, equal aspect, clipped to a sensible radius.
void DrawLandings(cv::Mat& canvas, const TrialsReportInput& in) {
  const cv::Rect area = kPanelArea[1];
  const double radius = in.success_radius_m > 0.0 && std::isfinite(in.success_radius_m) ? in.success_radius_m : 1.0;
  std::vector<double> dist;
  int missing = 0;
  for (const TrialsReportTrial& t : in.trials) {
    if (Finite(t.landing_H)) {
      dist.push_back(t.landing_H.norm());
    } else {
      ++missing;
    }
  }
  std::sort(dist.begin(), dist.end());
  // Big enough for the success circle with room around it and for most landings; a far
  // outlier must not shrink the rest to a dot.
  double range = 2.0 * radius;
  if (!dist.empty()) range = std::max(range, 1.5 * Quantile(dist, 0.95));
  rig::PlotAxes axes(canvas, area, -range, range, -range, range, true);
  const cv::Rect inner = InnerRect(canvas, area);
  axes.DrawFrame("landing points relative to home (x east, y north)", "x [m]", "y [m]");
  axes.Circle(0.0, 0.0, radius, kRadius);
  axes.Marker(0.0, 0.0, kHome, cv::MARKER_TRIANGLE_UP, 12);
  int off_panel = 0;
  for (const bool success : {true, false}) {
    for (const TrialsReportTrial& t : in.trials) {
      if (t.success != success || !Finite(t.landing_H)) continue;
      const cv::Point2d p = axes.ToPixel(t.landing_H.x(), t.landing_H.y());
      if (!Inside(inner, p)) ++off_panel;
      DrawOutcome(canvas, Place(inner, p), success);  // off-panel points sit on the border
    }
  }
  BoxedLegend(
      canvas, inner, axes,
      {{"success", kSuccess}, {"failure (cross)", kFailure}, {Format("success radius %.1f m", radius), kRadius}});
  std::string note = std::to_string(dist.size()) + " landings";
  if (off_panel > 0) note += ", " + std::to_string(off_panel) + " off-panel (drawn on the border)";
  if (missing > 0) note += ", " + std::to_string(missing) + " without a landing point";
  if (!dist.empty()) note += Format(", farthest %.1f m", dist.back());
  Caption(canvas, 1, note);
}

// The errors that can be plotted, and how far the error axes of panels 3 and 4 reach.
struct ErrorStats {
  std::vector<double> sorted;  // finite home errors, ascending
  int missing = 0;             // trials with a NaN (or infinite) home error
  double cep50 = 0.0, r95 = 0.0;
  double axis_max = 1.0;  // clipped like panel 2
};

ErrorStats Errors(const TrialsReportInput& in) {
  ErrorStats s;
  for (const TrialsReportTrial& t : in.trials) {
    if (std::isfinite(t.home_error_m)) {
      s.sorted.push_back(t.home_error_m);
    } else {
      ++s.missing;
    }
  }
  std::sort(s.sorted.begin(), s.sorted.end());
  const double radius = in.success_radius_m > 0.0 && std::isfinite(in.success_radius_m) ? in.success_radius_m : 1.0;
  if (s.sorted.empty()) {
    s.axis_max = 2.0 * radius;
    return s;
  }
  s.cep50 = Quantile(s.sorted, 0.50);
  s.r95 = Quantile(s.sorted, 0.95);
  const double clip = std::max(1.5 * s.r95, 2.0 * radius);
  s.axis_max = std::max(std::min(s.sorted.back(), clip), 1e-3) * 1.05;
  return s;
}

// Panel 3: empirical CDF of home_error_m.
void DrawCdf(cv::Mat& canvas, const TrialsReportInput& in, const ErrorStats& s) {
  const cv::Rect area = kPanelArea[2];
  const double lo = std::min(0.0, s.sorted.empty() ? 0.0 : s.sorted.front());
  rig::PlotAxes axes(canvas, area, lo, s.axis_max, 0.0, 1.05);
  const cv::Rect inner = InnerRect(canvas, area);
  axes.DrawFrame("empirical CDF of the home error", "home error [m]", "fraction");
  if (s.sorted.empty()) {
    Centred(canvas, inner, "no home errors", 0.8);
    Caption(canvas, 2, std::to_string(s.missing) + " trials without a home error");
    return;
  }
  const double n = static_cast<double>(s.sorted.size());
  // Errors past the axis are pinned just beyond its right edge (clipped there), so a huge
  // outlier never reaches the pixel mapping.
  const double x_edge = s.axis_max + 0.01 * (s.axis_max - lo);
  std::vector<cv::Point2d> steps = {{lo, 0.0}};
  for (std::size_t i = 0; i < s.sorted.size(); ++i) {
    const double x = std::min(s.sorted[i], x_edge);
    steps.emplace_back(x, static_cast<double>(i) / n);
    steps.emplace_back(x, static_cast<double>(i + 1) / n);
  }
  steps.emplace_back(x_edge, 1.0);
  const double radius = in.success_radius_m;
  if (std::isfinite(radius) && radius > 0.0) {
    VerticalLine(canvas, inner, axes, radius, kRadius, Format("r = %.1f m", radius), 2);
  }
  VerticalLine(canvas, inner, axes, s.cep50, kCep50, Format("CEP50 %.2f m", s.cep50), 0);
  VerticalLine(canvas, inner, axes, s.r95, kR95, Format("R95 %.2f m", s.r95), 1);
  axes.Polyline(steps, kCdf, 2);
  const auto beyond = std::count_if(s.sorted.begin(), s.sorted.end(), [&](double e) { return e > s.axis_max; });
  std::string note =
      std::to_string(s.sorted.size()) + " errors" + Format(", CEP50 %.2f m", s.cep50) + Format(", R95 %.2f m", s.r95);
  if (beyond > 0) note += ", " + std::to_string(beyond) + Format(" beyond %.1f m", s.axis_max);
  if (s.missing > 0) note += ", " + std::to_string(s.missing) + " without an error (skipped)";
  Caption(canvas, 2, note);
}

// Panel 4: home_error_m against the chosen parameter (or the trial index).
void DrawScatter(cv::Mat& canvas, const TrialsReportInput& in, const ErrorStats& s) {
  const cv::Rect area = kPanelArea[3];
  const bool by_index = in.parameter_name.empty();
  struct Dot {
    double x, e;
    bool success;
  };
  std::vector<Dot> dots;
  int no_parameter = 0;
  for (const TrialsReportTrial& t : in.trials) {
    if (!std::isfinite(t.home_error_m)) continue;
    double x = static_cast<double>(t.index);
    if (!by_index) {
      if (!t.parameter || !std::isfinite(*t.parameter)) {
        ++no_parameter;
        continue;
      }
      x = *t.parameter;
    }
    dots.push_back({x, t.home_error_m, t.success});
  }
  double x0 = 0.0, x1 = 1.0;
  if (!dots.empty()) {
    x0 = x1 = dots.front().x;
    for (const Dot& d : dots) {
      x0 = std::min(x0, d.x);
      x1 = std::max(x1, d.x);
    }
  }
  rig::PlotAxes::Pad(x0, x1, 0.05, by_index ? 2.0 : 1e-6);
  const double y0 = std::min(0.0, s.sorted.empty() ? 0.0 : s.sorted.front());
  rig::PlotAxes axes(canvas, area, x0, x1, y0, s.axis_max);
  const cv::Rect inner = InnerRect(canvas, area);
  const std::string x_label = by_index ? "trial" : in.parameter_name;
  axes.DrawFrame("home error vs " + x_label, x_label, "e [m]");
  if (std::isfinite(in.success_radius_m) && in.success_radius_m > 0.0) {
    HorizontalLine(canvas, inner, axes, in.success_radius_m, kRadius, Format("r = %.1f m", in.success_radius_m));
  }
  int off_panel = 0;
  for (const bool success : {true, false}) {
    for (const Dot& d : dots) {
      if (d.success != success) continue;
      if (d.e > s.axis_max) ++off_panel;  // as panel 3 counts them
      DrawOutcome(canvas, Place(inner, axes.ToPixel(d.x, d.e)), success);
    }
  }
  if (dots.empty()) {
    Centred(canvas, inner, by_index ? "no home errors" : "no trial has " + in.parameter_name, 0.8);
  } else {
    BoxedLegend(canvas, inner, axes, {{"success", kSuccess}, {"failure (cross)", kFailure}});
  }
  std::string note = std::to_string(dots.size()) + " trials";
  if (off_panel > 0) note += ", " + std::to_string(off_panel) + " off-panel (drawn on the top border)";
  if (s.missing > 0) note += ", " + std::to_string(s.missing) + " without an error (skipped)";
  if (no_parameter > 0) note += ", " + std::to_string(no_parameter) + " without " + in.parameter_name;
  Caption(canvas, 3, note);
}

void Header(cv::Mat& canvas, const TrialsReportInput& in) {
  cv::putText(canvas, in.title, {20, 28}, kFont, 0.7, kInk, 1, cv::LINE_AA);
  if (in.trials.empty()) return;
  int successes = 0;
  std::map<std::string, int> outcomes;  // ordered: a fixed text
  for (const TrialsReportTrial& t : in.trials) {
    successes += t.success ? 1 : 0;
    ++outcomes[t.outcome.empty() ? "?" : t.outcome];
  }
  std::string line = std::to_string(in.trials.size()) + " trials, " + std::to_string(successes) +
                     Format(" landed within %.1f m", in.success_radius_m) + " (" +
                     Format("%.1f%%)", 100.0 * successes / static_cast<double>(in.trials.size())) + "; outcomes:";
  for (const auto& [name, count] : outcomes) line += " " + name + " " + std::to_string(count);
  cv::putText(canvas, line, {20, 52}, kFont, 0.5, kInk, 1, cv::LINE_AA);
}

void WritePng(const cv::Mat& canvas, const std::string& path) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", canvas, bytes);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot encode the trials report");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write the trials report");
}

}  // namespace

void WriteTrialsReport(const TrialsReportInput& input, const std::string& png_path) {
  cv::Mat canvas(kHeight, kWidth, CV_8UC3, kWhite);
  Header(canvas, input);
  if (input.trials.empty()) {
    Centred(canvas, {0, 60, kWidth, kHeight - 60}, "no trials", 2.0);
  } else {
    DrawTracks(canvas, input);
    DrawLandings(canvas, input);
    const ErrorStats errors = Errors(input);
    DrawCdf(canvas, input, errors);
    DrawScatter(canvas, input, errors);
  }
  WritePng(canvas, png_path);
}

}  // namespace boomerang::tools::trials

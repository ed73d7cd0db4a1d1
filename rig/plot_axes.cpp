#include "rig/plot_axes.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace boomerang::rig {

namespace {
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
// Room left of the axes for the tick labels and, beside them, the upright y label.
constexpr int kLeftMargin = 88;

// A "nice" tick step (1, 2 or 5 times a power of ten) for about `target` ticks.
double NiceStep(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10 * mag;
}

// Text turned a quarter left (reading bottom to top), centred on `centre`: drawn on the
// region turned a quarter right and turned back, so the background stays as it was.
void PutTextUpwards(cv::Mat& canvas, const std::string& text, cv::Point centre, int font, double scale,
                    const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, 1, &baseline);
  const int w = size.height + baseline + 2, h = size.width + 2;  // the region on the canvas
  const cv::Rect region = cv::Rect(centre.x - w / 2, centre.y - h / 2, w, h) & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (region.empty()) return;
  cv::Mat turned;
  cv::rotate(canvas(region), turned, cv::ROTATE_90_CLOCKWISE);
  cv::putText(turned, text, {1, turned.rows - baseline - 1}, font, scale, color, 1, cv::LINE_AA);
  cv::rotate(turned, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  turned.copyTo(canvas(region));
}

std::string Label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;  // a tick at zero reached by steps is -1e-14, not "-0"
  char buf[32];
  if (step >= 1.0) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(std::ceil(-std::log10(step))), v);
  }
  return buf;
}
}  // namespace

PlotAxes::PlotAxes(cv::Mat& canvas, cv::Rect area, double x_min, double x_max, double y_min, double y_max,
                   bool equal_aspect)
    : canvas_(canvas),
      plot_(area.x + kLeftMargin, area.y + 30, area.width - kLeftMargin - 20, area.height - 75),
      x_min_(x_min),
      x_max_(x_max),
      y_min_(y_min),
      y_max_(y_max) {
  if (equal_aspect) {
    const double sx = (x_max_ - x_min_) / plot_.width, sy = (y_max_ - y_min_) / plot_.height;
    const double s = std::max(sx, sy);
    const double cx = 0.5 * (x_min_ + x_max_), cy = 0.5 * (y_min_ + y_max_);
    x_min_ = cx - 0.5 * s * plot_.width;
    x_max_ = cx + 0.5 * s * plot_.width;
    y_min_ = cy - 0.5 * s * plot_.height;
    y_max_ = cy + 0.5 * s * plot_.height;
  }
}

void PlotAxes::Pad(double& lo, double& hi, double fraction, double min_span) {
  if (hi - lo < min_span) {
    const double c = 0.5 * (lo + hi);
    lo = c - 0.5 * min_span;
    hi = c + 0.5 * min_span;
  }
  const double m = (hi - lo) * fraction;
  lo -= m;
  hi += m;
}

cv::Point2d PlotAxes::ToPixel(double x, double y) const {
  const double u = plot_.x + (x - x_min_) / (x_max_ - x_min_) * plot_.width;
  const double v = plot_.y + plot_.height - (y - y_min_) / (y_max_ - y_min_) * plot_.height;
  return {u, v};
}

void PlotAxes::DrawFrame(const std::string& title, const std::string& x_label, const std::string& y_label) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double xs = NiceStep(x_max_ - x_min_, 6), ys = NiceStep(y_max_ - y_min_, 5);
  for (double x = std::ceil(x_min_ / xs) * xs; x <= x_max_; x += xs) {
    const cv::Point2d p = ToPixel(x, y_min_);
    cv::line(canvas_, {static_cast<int>(p.x), plot_.y}, {static_cast<int>(p.x), plot_.y + plot_.height}, kGrid);
    cv::putText(canvas_, Label(x, xs), {static_cast<int>(p.x) - 12, plot_.y + plot_.height + 18}, font, 0.4, kInk);
  }
  for (double y = std::ceil(y_min_ / ys) * ys; y <= y_max_; y += ys) {
    const cv::Point2d p = ToPixel(x_min_, y);
    cv::line(canvas_, {plot_.x, static_cast<int>(p.y)}, {plot_.x + plot_.width, static_cast<int>(p.y)}, kGrid);
    cv::putText(canvas_, Label(y, ys), {plot_.x - 60, static_cast<int>(p.y) + 4}, font, 0.4, kInk);
  }
  cv::rectangle(canvas_, plot_, kInk);
  cv::putText(canvas_, title, {plot_.x, plot_.y - 10}, font, 0.55, kInk, 1, cv::LINE_AA);
  cv::putText(canvas_, x_label, {plot_.x + plot_.width / 2 - 30, plot_.y + plot_.height + 40}, font, 0.45, kInk, 1,
              cv::LINE_AA);
  // Upright along the left edge, clear of the title above the axes and the tick labels.
  PutTextUpwards(canvas_, y_label, {plot_.x - kLeftMargin + 12, plot_.y + plot_.height / 2}, font, 0.45, kInk);
}

void PlotAxes::Polyline(const std::vector<cv::Point2d>& data, const cv::Scalar& color, int thickness) {
  if (data.size() < 2) return;
  std::vector<cv::Point> px;
  px.reserve(data.size());
  for (const auto& d : data) {
    const cv::Point2d p = ToPixel(d.x, d.y);
    px.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  }
  cv::Mat roi = canvas_(plot_);
  for (auto& p : px) p -= plot_.tl();
  cv::polylines(roi, px, false, color, thickness, cv::LINE_AA);
}

void PlotAxes::Marker(double x, double y, const cv::Scalar& color, int marker, int size) {
  const cv::Point2d p = ToPixel(x, y);
  cv::drawMarker(canvas_, {static_cast<int>(p.x), static_cast<int>(p.y)}, color, marker, size, 2, cv::LINE_AA);
}

void PlotAxes::Circle(double x, double y, double radius, const cv::Scalar& color) {
  // Drawn inside the plotting rectangle only (a circle larger than the axes is clipped).
  const cv::Point2d c = ToPixel(x, y), e = ToPixel(x + radius, y);
  cv::Mat inner = canvas_(plot_);
  const double r = std::abs(e.x - c.x);
  if (r > 1e6) return;
  cv::circle(inner, {static_cast<int>(c.x) - plot_.x, static_cast<int>(c.y) - plot_.y}, static_cast<int>(r), color, 1,
             cv::LINE_AA);
}

void PlotAxes::Legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  int y = plot_.y + 16;
  for (const auto& [text, color] : entries) {
    cv::line(canvas_, {plot_.x + 10, y - 4}, {plot_.x + 30, y - 4}, color, 2);
    cv::putText(canvas_, text, {plot_.x + 36, y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1, cv::LINE_AA);
    y += 16;
  }
}

}  // namespace boomerang::rig

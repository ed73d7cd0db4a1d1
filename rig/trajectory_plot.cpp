#include "rig/trajectory_plot.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "rig/plot_axes.h"

namespace boomerang::rig {

namespace {
const cv::Scalar kTrue(180, 90, 20);       // blue (BGR)
const cv::Scalar kEstimate(20, 130, 240);  // orange
const cv::Scalar kSetpoint(90, 170, 60);   // green
const cv::Scalar kJammer(40, 40, 200);     // red
const cv::Scalar kMap(200, 200, 200);      // light grey
const cv::Scalar kGpsLost(160, 30, 160);   // purple
}  // namespace

void WriteTrajectoryPlot(const std::string& path, const std::vector<TrajectoryRow>& rows,
                         const PlotAnnotations& notes) {
  cv::Mat canvas(900, 1300, CV_8UC3, cv::Scalar(255, 255, 255));
  if (rows.empty()) throw std::runtime_error(path + ": no trajectory to plot");

  double x0 = 0, x1 = 0, y0 = 0, y1 = 0, z0 = 0, z1 = 0;
  for (const auto& r : rows) {
    x0 = std::min({x0, r.x, r.est_x});
    x1 = std::max({x1, r.x, r.est_x});
    y0 = std::min({y0, r.y, r.est_y});
    y1 = std::max({y1, r.y, r.est_y});
    z0 = std::min({z0, r.z, r.est_z});
    z1 = std::max({z1, r.z, r.est_z});
  }
  // A jammer zone much larger than the flight (one that covers the whole field) would
  // shrink the flight to a dot: then it is drawn clipped, not fitted.
  const double span = std::max(x1 - x0, y1 - y0);
  if (notes.jammer && notes.jammer_radius_m <= 2.0 * std::max(span, 1.0)) {
    x0 = std::min(x0, notes.jammer_center_W.x() - notes.jammer_radius_m);
    x1 = std::max(x1, notes.jammer_center_W.x() + notes.jammer_radius_m);
    y0 = std::min(y0, notes.jammer_center_W.y() - notes.jammer_radius_m);
    y1 = std::max(y1, notes.jammer_center_W.y() + notes.jammer_radius_m);
  }
  PlotAxes::Pad(x0, x1, 0.05, 4.0);
  PlotAxes::Pad(y0, y1, 0.05, 4.0);
  PlotAxes::Pad(z0, z1, 0.05, 2.0);

  PlotAxes top(canvas, {0, 0, 620, 900}, x0, x1, y0, y1, true);
  top.DrawFrame("top view " + notes.title, "east x [m]", "north y [m]");
  std::vector<cv::Point2d> truth_xy, est_xy, truth_tz, est_tz, set_tz;
  for (const auto& r : rows) {
    truth_xy.emplace_back(r.x, r.y);
    est_xy.emplace_back(r.est_x, r.est_y);
    truth_tz.emplace_back(r.t, r.z);
    est_tz.emplace_back(r.t, r.est_z);
    set_tz.emplace_back(r.t, r.dest_z);
  }
  // The map under everything, thinned to at most ~40k dots so the plot stays quick.
  const std::size_t step = std::max<std::size_t>(1, notes.map_points_W.size() / 40000);
  for (std::size_t i = 0; i < notes.map_points_W.size(); i += step) {
    const Eigen::Vector2d& p = notes.map_points_W[i];
    if (p.x() < x0 || p.x() > x1 || p.y() < y0 || p.y() > y1) continue;
    const cv::Point2d px = top.ToPixel(p.x(), p.y());
    cv::circle(canvas, cv::Point(static_cast<int>(px.x), static_cast<int>(px.y)), 0, kMap, -1);  // clipped
  }
  if (notes.jammer) top.Circle(notes.jammer_center_W.x(), notes.jammer_center_W.y(), notes.jammer_radius_m, kJammer);
  top.Polyline(est_xy, kEstimate, 1);
  top.Polyline(truth_xy, kTrue, 2);
  top.Marker(notes.home_W.x(), notes.home_W.y(), cv::Scalar(0, 0, 0), cv::MARKER_TRIANGLE_UP, 14);
  top.Marker(rows.back().x, rows.back().y, kTrue, cv::MARKER_CROSS, 14);
  // Where the fix was lost (first row without GPS after one with it).
  double lost_t = -1.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i - 1].gps_ok && !rows[i].gps_ok) {
      top.Marker(rows[i].x, rows[i].y, kGpsLost, cv::MARKER_DIAMOND, 14);
      lost_t = rows[i].t;
      break;
    }
  }
  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"truth", kTrue}, {"nav estimate", kEstimate}};
  if (!notes.map_points_W.empty()) legend.emplace_back("map points", kMap);
  if (lost_t >= 0.0) legend.emplace_back("GPS lost", kGpsLost);
  if (notes.jammer) legend.emplace_back("jammer zone", kJammer);
  legend.emplace_back("home (triangle), landing (cross)", cv::Scalar(0, 0, 0));
  top.Legend(legend);

  const double t0 = rows.front().t, t1 = std::max(rows.back().t, rows.front().t + 1.0);
  std::vector<cv::Point2d> error_t;
  double e_max = 1.0;
  for (const auto& r : rows) {
    const double e = std::hypot(r.est_x - r.x, r.est_y - r.y);
    error_t.emplace_back(r.t, e);
    e_max = std::max(e_max, e);
  }
  PlotAxes err(canvas, {640, 450, 660, 450}, t0, t1, 0.0, e_max * 1.05);
  err.DrawFrame("localisation error (horizontal, nav estimate vs truth)", "t [s]", "error [m]");
  if (lost_t >= 0.0) err.Polyline({{lost_t, 0.0}, {lost_t, e_max * 1.05}}, kGpsLost, 1);
  err.Polyline(error_t, kEstimate, 1);
  err.Legend(lost_t >= 0.0
                 ? std::vector<std::pair<std::string, cv::Scalar>>{{"error", kEstimate}, {"GPS lost", kGpsLost}}
                 : std::vector<std::pair<std::string, cv::Scalar>>{{"error", kEstimate}});

  PlotAxes side(canvas, {640, 0, 660, 450}, t0, t1, z0, z1);
  side.DrawFrame("height", "t [s]", "z [m]");
  side.Polyline(set_tz, kSetpoint, 1);
  side.Polyline(est_tz, kEstimate, 1);
  side.Polyline(truth_tz, kTrue, 2);
  side.Legend({{"truth", kTrue}, {"nav estimate", kEstimate}, {"destination", kSetpoint}});

  if (!cv::imwrite(path, canvas)) throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace boomerang::rig

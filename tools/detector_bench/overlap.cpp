#include "tools/detector_bench/overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "tools/detector_bench/homography.h"
#include "tools/detector_bench/point_grid.h"
#include "tools/detector_bench/tracking.h"

namespace boomerang::tools::detector_bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kColumns = 96;  // integration columns of the numeric overlap

double Det(const cv::Matx22d& M) { return M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0); }

// Area of the intersection of two discs (radii r1, r2, centres d apart).
double LensArea(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return kPi * rmin * rmin;
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * std::sqrt(std::max(0.0, k));
}

// Intersection over union of `b` and the unit disc, `b` given as (y - d)^T N (y - d) <= 1.
double UnitDiscIoU(const cv::Point2d& d, const cv::Matx22d& N) {
  const double det = Det(N);
  const double area_b = kPi / std::sqrt(det);
  const double extent = std::sqrt(N(1, 1) / det);  // half-width of b along the first axis
  const double lo = std::max(-1.0, d.x - extent), hi = std::min(1.0, d.x + extent);
  if (!(hi > lo)) return 0.0;
  const double h = (hi - lo) / kColumns;
  double inter = 0.0;
  for (int k = 0; k < kColumns; ++k) {
    const double y1 = lo + (k + 0.5) * h;
    const double disc = std::sqrt(std::max(0.0, 1.0 - y1 * y1));
    const double u = y1 - d.x;
    const double q = N(1, 1) - u * u * det;
    if (q <= 0.0) continue;
    const double mid = d.y - N(0, 1) * u / N(1, 1);
    const double half = std::sqrt(q) / N(1, 1);
    const double len = std::min(disc, mid + half) - std::max(-disc, mid - half);
    if (len > 0.0) inter += len * h;
  }
  return inter / (kPi + area_b - inter);
}

}  // namespace

double Ellipse::Area() const { return kPi / std::sqrt(Det(M)); }
double Ellipse::EquivalentRadius() const { return std::pow(Det(M), -0.25); }
double Ellipse::MajorRadius() const {
  const double tr = M(0, 0) + M(1, 1);
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - Det(M)));
  return 1.0 / std::sqrt(0.5 * tr - disc);
}
bool Ellipse::IsCircle() const {
  const double scale = std::abs(M(0, 0)) + std::abs(M(1, 1));
  return std::abs(M(0, 1)) <= 1e-9 * scale && std::abs(M(1, 0)) <= 1e-9 * scale &&
         std::abs(M(0, 0) - M(1, 1)) <= 1e-9 * scale;
}
Ellipse Ellipse::Scaled(double s) const { return {centre, M * (1.0 / (s * s))}; }
Ellipse Ellipse::Circle(const cv::Point2d& centre, double radius) {
  const double k = 1.0 / (radius * radius);
  return {centre, cv::Matx22d(k, 0.0, 0.0, k)};
}

double OverlapError(const Ellipse& a, const Ellipse& b) {
  if (a.IsCircle() && b.IsCircle()) {
    const double ra = 1.0 / std::sqrt(a.M(0, 0)), rb = 1.0 / std::sqrt(b.M(0, 0));
    const double d = std::hypot(a.centre.x - b.centre.x, a.centre.y - b.centre.y);
    const double inter = LensArea(ra, rb, d);
    return 1.0 - inter / (kPi * ra * ra + kPi * rb * rb - inter);
  }
  // y = L^T (x - c_a) maps `a` to the unit disc (M_a = L L^T); IoU is affine invariant.
  const double l11 = std::sqrt(a.M(0, 0));
  const double l21 = a.M(1, 0) / l11;
  const double l22 = std::sqrt(std::max(1e-300, a.M(1, 1) - l21 * l21));
  const cv::Matx22d Lt(l11, l21, 0.0, l22);
  const cv::Matx22d Linv(1.0 / l11, 0.0, -l21 / (l11 * l22), 1.0 / l22);
  const cv::Vec2d dc(b.centre.x - a.centre.x, b.centre.y - a.centre.y);
  const cv::Vec2d d = Lt * dc;
  const cv::Matx22d N = Linv * b.M * Linv.t();
  const cv::Matx22d Ns(N(0, 0), 0.5 * (N(0, 1) + N(1, 0)), 0.5 * (N(0, 1) + N(1, 0)), N(1, 1));
  return 1.0 - UnitDiscIoU(cv::Point2d(d[0], d[1]), Ns);
}

bool MapRegion(const cv::KeyPoint& k, const cv::Matx33d& H, Ellipse& out) {
  const cv::Point2d p(k.pt.x, k.pt.y);
  if (!Apply(H, p, out.centre)) return false;
  const double r = std::max(0.5, 0.5 * static_cast<double>(k.size));
  const cv::Matx22d J = Jacobian(H, p);
  if (!(std::abs(Det(J)) > 1e-12)) return false;
  const cv::Matx22d Ji = J.inv();
  out.M = Ji.t() * Ji * (1.0 / (r * r));
  return true;
}

CommonPart FindCommonPart(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                          const cv::Matx33d& H_ab, cv::Size size_a, cv::Size size_b) {
  CommonPart part;
  const cv::Matx33d H_ba = H_ab.inv();
  part.a_in_b.resize(a.size());
  part.a_common.assign(a.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    cv::Point2d q;
    const bool inside = RegionInside(H_ab, cv::Point2d(a[i].pt.x, a[i].pt.y), 0.5 * a[i].size, size_b, q);
    if (inside && MapRegion(a[i], H_ab, part.a_in_b[i])) {
      part.a_common[i] = 1;
      ++part.common_a;
    }
  }
  part.b.resize(b.size());
  part.b_common.assign(b.size(), 0);
  for (std::size_t j = 0; j < b.size(); ++j) {
    const cv::Point2d p(b[j].pt.x, b[j].pt.y);
    part.b[j] = Ellipse::Circle(p, std::max(0.5, 0.5 * static_cast<double>(b[j].size)));
    cv::Point2d q;
    if (RegionInside(H_ba, p, 0.5 * b[j].size, size_a, q)) {
      part.b_common[j] = 1;
      ++part.common_b;
    }
  }
  return part;
}

double PairOverlapError(const CommonPart& part, int i, int j, const RepeatabilityParams& params) {
  const Ellipse& ea = part.a_in_b[static_cast<std::size_t>(i)];
  const double s = params.normalised_radius_px / ea.EquivalentRadius();
  return OverlapError(ea.Scaled(s), part.b[static_cast<std::size_t>(j)].Scaled(s));
}

double RepeatabilityResult::RepeatabilityPercent() const {
  const int denom = std::min(common_a, common_b);
  return denom > 0 ? 100.0 * static_cast<double>(correspondences.size()) / denom : 0.0;
}

RepeatabilityResult Repeatability(const CommonPart& part, const RepeatabilityParams& params) {
  ValidateParams("repeatability", params);
  RepeatabilityResult result;
  result.common_a = part.common_a;
  result.common_b = part.common_b;
  const double keep = 1.0 - params.max_overlap_error;  // least IoU
  // IoU <= min(area) / max(area), so only regions of similar size can correspond: the
  // second image's regions go into bins of equivalent radius a factor `step` wide, and a
  // region looks only into the bins its size allows (at most three).
  const double step = 1.0 / std::sqrt(keep);
  struct Bin {
    std::vector<int> index;
    std::vector<cv::Point2d> centres;
    std::vector<double> major;
    double major_max = 0.0;
  };
  std::map<int, Bin> bins;  // ordered: the same candidates in the same order every run
  const auto bin_of = [step](double radius) { return static_cast<int>(std::floor(std::log(radius) / std::log(step))); };
  for (std::size_t j = 0; j < part.b.size(); ++j) {
    if (!part.b_common[j]) continue;
    Bin& bin = bins[bin_of(part.b[j].EquivalentRadius())];
    bin.index.push_back(static_cast<int>(j));
    bin.centres.push_back(part.b[j].centre);
    bin.major.push_back(part.b[j].MajorRadius());
    bin.major_max = std::max(bin.major_max, bin.major.back());
  }
  std::map<int, PointGrid> grids;
  for (const auto& [k, bin] : bins) grids.emplace(k, PointGrid(bin.centres, std::max(1.0, bin.major_max)));
  // Two circles: IoU falls with the distance of the centres, so one bisection per radius
  // pair gives the largest distance that passes (kept for the few pairs a detector with a
  // fixed size produces; beyond that each pair is computed).
  std::map<std::pair<double, double>, double> circle_reach;
  const auto reach = [&](double ra, double rb) {
    const auto key = std::make_pair(ra, rb);
    const auto it = circle_reach.find(key);
    if (it != circle_reach.end()) return it->second;
    double lo = 0.0, hi = ra + rb;
    if (circle_reach.size() >= 64) return hi;  // many sizes: no shortcut, every pair exact
    const Ellipse ca = Ellipse::Circle({0.0, 0.0}, ra);
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (OverlapError(ca, Ellipse::Circle({mid, 0.0}, rb)) <= params.max_overlap_error ? lo : hi) = mid;
    }
    // hi fails the test, so every distance up to it is computed exactly.
    circle_reach.emplace(key, hi);
    return hi;
  };
  std::vector<std::tuple<double, int, int>> candidates;
  std::vector<int> near;
  for (std::size_t i = 0; i < part.a_in_b.size(); ++i) {
    if (!part.a_common[i]) continue;
    const Ellipse& ea = part.a_in_b[i];
    const double req = ea.EquivalentRadius();
    const double s = params.normalised_radius_px / req;
    const Ellipse na = ea.Scaled(s);
    const double ra = na.MajorRadius(), area_a = na.Area();
    const bool circle_a = na.IsCircle();
    const int b0 = bin_of(req * std::sqrt(keep)), b1 = bin_of(req / std::sqrt(keep));
    for (int k = b0; k <= b1; ++k) {
      const auto bit = bins.find(k);
      if (bit == bins.end()) continue;
      const Bin& bin = bit->second;
      // Within reach of the bin's largest region: the rectangle bound below with
      // max(area) >= area_a and min(r) <= ra.
      grids.at(k).Near(ea.centre, std::max(0.0, ra + s * bin.major_max - keep * area_a / (2.0 * ra)), near);
      for (const int q : near) {
        const int j = bin.index[static_cast<std::size_t>(q)];
        const Ellipse nb = part.b[static_cast<std::size_t>(j)].Scaled(s);
        const double rb = s * bin.major[static_cast<std::size_t>(q)], area_b = nb.Area();
        const double big = std::max(area_a, area_b);
        if (std::min(area_a, area_b) < keep * big) continue;
        const double dx = ea.centre.x - nb.centre.x, dy = ea.centre.y - nb.centre.y;
        const double d = std::sqrt(dx * dx + dy * dy);
        // The intersection lies in the lens of the circumscribed discs, itself inside a
        // rectangle 2 min(r) by (ra + rb - d).
        if (2.0 * std::min(ra, rb) * (ra + rb - d) < keep * big) continue;
        if (circle_a && nb.IsCircle()) {
          if (d > reach(ra, rb)) continue;
        } else if (LensArea(ra, rb, d) < keep * big) {
          continue;
        }
        const double err = OverlapError(na, nb);
        if (err <= params.max_overlap_error) candidates.emplace_back(err, static_cast<int>(i), j);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> used_a(part.a_in_b.size(), 0), used_b(part.b.size(), 0);
  for (const auto& [err, i, j] : candidates) {
    if (used_a[static_cast<std::size_t>(i)] || used_b[static_cast<std::size_t>(j)]) continue;
    used_a[static_cast<std::size_t>(i)] = used_b[static_cast<std::size_t>(j)] = 1;
    result.correspondences.push_back({i, j, err});
  }
  std::sort(result.correspondences.begin(), result.correspondences.end(),
            [](const Correspondence& x, const Correspondence& y) { return x.a < y.a; });
  return result;
}

RepeatabilityResult Repeatability(const std::vector<cv::KeyPoint>& a, const std::vector<cv::KeyPoint>& b,
                                  const cv::Matx33d& H_ab, cv::Size size_a, cv::Size size_b,
                                  const RepeatabilityParams& params) {
  return Repeatability(FindCommonPart(a, b, H_ab, size_a, size_b), params);
}

}  // namespace boomerang::tools::detector_bench

#include "tools/trials/trials_report.h"

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rig/plot_axes.h"

namespace boomerang::tools::trials {
namespace {

namespace fs = std::filesystem;

// The report's layout and colours (trials_report.cpp): a 2x2 grid of panels under a header.
const cv::Rect kPanelArea[4] = {{0, 60, 800, 540}, {800, 60, 800, 540}, {0, 650, 800, 510}, {800, 650, 800, 510}};
const cv::Scalar kSuccess(30, 170, 30);
const cv::Scalar kFailure(30, 30, 220);
const cv::Scalar kCdf(180, 90, 20);
const cv::Scalar kR95(120, 40, 120);

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("boomerang_trials_report_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// The plotting rectangle rig::PlotAxes gives an area (read through its mapping).
cv::Rect Inner(const cv::Rect& area) {
  cv::Mat scratch(1, 1, CV_8UC3);
  const rig::PlotAxes probe(scratch, area, 0.0, 1.0, 0.0, 1.0);
  const cv::Point2d tl = probe.ToPixel(0.0, 1.0), br = probe.ToPixel(1.0, 0.0);
  return {cv::Point(static_cast<int>(std::lround(tl.x)), static_cast<int>(std::lround(tl.y))),
          cv::Point(static_cast<int>(std::lround(br.x)), static_cast<int>(std::lround(br.y)))};
}

bool Near(const cv::Vec3b& p, const cv::Scalar& c, int tol = 40) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] - static_cast<int>(c[k])) > tol) return false;
  }
  return true;
}

// The pixels of one colour inside `region`, less the legend's corner (top left of the plot).
struct Blob {
  std::vector<cv::Point> points;
  cv::Rect box() const { return points.empty() ? cv::Rect() : cv::boundingRect(points); }
  cv::Point2d centroid() const {
    cv::Point2d c(0, 0);
    for (const cv::Point& p : points) c += cv::Point2d(p.x, p.y);
    return points.empty() ? c : c * (1.0 / static_cast<double>(points.size()));
  }
};

Blob Find(const cv::Mat& img, const cv::Rect& region, const cv::Scalar& colour, bool skip_legend = true, int tol = 40) {
  const cv::Rect legend(region.x, region.y, 300, 100);
  Blob b;
  for (int y = region.y; y < region.y + region.height; ++y) {
    for (int x = region.x; x < region.x + region.width; ++x) {
      if (skip_legend && legend.contains({x, y})) continue;
      if (Near(img.at<cv::Vec3b>(y, x), colour, tol)) b.points.emplace_back(x, y);
    }
  }
  return b;
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

cv::Mat WriteAndRead(const TrialsReportInput& in, const std::string& path) {
  WriteTrialsReport(in, path);
  REQUIRE(fs::exists(path));
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  CHECK(img.cols == 1600);
  CHECK(img.rows == 1200);
  return img;
}

std::vector<Eigen::Vector2d> Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n = 50) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return out;
}

TrialsReportTrial Trial(int index, bool success, double error) {
  TrialsReportTrial t;
  t.index = index;
  t.success = success;
  t.outcome = success ? "landed" : "crashed";
  t.home_error_m = error;
  t.landing_H = Eigen::Vector2d(error, 0.0);
  return t;
}

TEST_CASE("Trials report: tracks drawn where they flew, north up, success and failure coloured apart",
          "[rig][trials][report]") {
  TempDir dir("tracks");
  TrialsReportInput in;
  in.title = "tracks";
  // A success flies 400 m east from its home; a failure, from the end of that, 300 m north.
  TrialsReportTrial a = Trial(0, true, 1.0);
  a.home_W = Eigen::Vector2d(0, 0);
  a.track_W = Line({0, 0}, {400, 0});
  TrialsReportTrial b = Trial(1, false, 40.0);
  b.home_W = Eigen::Vector2d(400, 0);
  b.track_W = Line({400, 0}, {400, 300});
  b.gps_lost_H = Eigen::Vector2d(0, 150);
  in.trials = {a, b};
  const cv::Mat img = WriteAndRead(in, dir.File("report.png"));

  const cv::Rect inner = Inner(kPanelArea[0]);
  const Blob east = Find(img, inner, kSuccess), north = Find(img, inner, kFailure);
  REQUIRE(east.points.size() > 300);
  REQUIRE(north.points.size() > 200);
  const cv::Rect e = east.box(), n = north.box();
  INFO("success track box " << e << ", failure track box " << n);
  // Equal aspect: the 400 m east line is 4/3 the length of the 300 m north one.
  CHECK(e.height <= 8);
  CHECK(e.width > 350);
  CHECK(n.width <= 8);
  CHECK(n.height > 250);
  CHECK(static_cast<double>(e.width) / n.height == Approx(4.0 / 3.0).epsilon(0.05));
  // The north line starts at the east end of the east line and goes up the picture.
  CHECK(std::abs(n.x + n.width / 2 - (e.x + e.width)) <= 6);
  CHECK(std::abs(n.y + n.height - (e.y + e.height / 2)) <= 8);
}

TEST_CASE("Trials report: the shared orthophoto lies under the tracks, georeferenced", "[rig][trials][report]") {
  TempDir dir("ortho");
  // 1200 x 1200 px at 0.25 m/px (300 m square), four coloured quadrants, world origin at
  // its centre: NW blue, NE yellow, SW magenta, SE black.
  cv::Mat photo(1200, 1200, CV_8UC3);
  const cv::Vec3b nw(255, 0, 0), ne(0, 255, 255), sw(255, 0, 255), se(0, 0, 0);
  for (int r = 0; r < photo.rows; ++r) {
    for (int c = 0; c < photo.cols; ++c) {
      photo.at<cv::Vec3b>(r, c) = r < 600 ? (c < 600 ? nw : ne) : (c < 600 ? sw : se);
    }
  }
  REQUIRE(cv::imwrite(dir.File("quad.png"), photo));
  std::ofstream(dir.File("quad.wld")) << "0.25\n0\n0\n-0.25\n5000.125\n8000.125\n";
  render::WorldParams world;
  world.type = render::WorldParams::Type::kOrthophoto;
  world.orthophoto.image = dir.File("quad.png");
  world.orthophoto.unit_m = 1.0;

  TrialsReportInput in;
  in.shared_world = world;
  for (int i = 0; i < 2; ++i) {
    TrialsReportTrial t = Trial(i, true, 1.0);
    const double x = i == 0 ? -60.0 : 60.0;  // two tracks north, symmetric about the origin
    t.home_W = Eigen::Vector2d(x, -100);
    t.track_W = Line({x, -100}, {x, 100});
    in.trials.push_back(t);
  }
  const cv::Mat img = WriteAndRead(in, dir.File("report.png"));
  const cv::Rect inner = Inner(kPanelArea[0]);
  // The photo is washed towards white (60 % photo).
  const auto washed = [](const cv::Vec3b& v) {
    return cv::Scalar(0.6 * v[0] + 102, 0.6 * v[1] + 102, 0.6 * v[2] + 102);
  };
  const Blob b_nw = Find(img, inner, washed(nw), false, 12), b_ne = Find(img, inner, washed(ne), false, 12),
             b_sw = Find(img, inner, washed(sw), false, 12), b_se = Find(img, inner, washed(se), false, 12);
  for (const Blob* b : {&b_nw, &b_ne, &b_sw, &b_se}) CHECK(b->points.size() > 10000);
  CHECK(b_nw.centroid().x < b_ne.centroid().x);
  CHECK(b_sw.centroid().x < b_se.centroid().x);
  CHECK(b_nw.centroid().y < b_sw.centroid().y);
  CHECK(b_ne.centroid().y < b_se.centroid().y);
  // The quadrants meet at the world origin: halfway between the two tracks (columns),
  // halfway along them (rows). The legend's sample line (left of the tracks) is left out.
  Blob left, right;
  const Blob tracks = Find(img, inner, kSuccess, false);
  for (const cv::Point& p : tracks.points) {
    if (p.x < inner.x + 60) continue;
    (p.x < inner.x + inner.width / 2 ? left : right).points.push_back(p);
  }
  REQUIRE(left.points.size() > 300);
  REQUIRE(right.points.size() > 300);
  const cv::Rect rb = right.box();
  CHECK(rb.width <= 8);
  CHECK(left.box().width <= 8);
  const cv::Point c(static_cast<int>(std::lround(0.5 * (left.centroid().x + right.centroid().x))),
                    rb.y + rb.height / 2);
  INFO("origin at " << c << ", right track " << rb);
  CHECK(Near(img.at<cv::Vec3b>(c.y - 8, c.x - 8), washed(nw), 12));
  CHECK(Near(img.at<cv::Vec3b>(c.y - 8, c.x + 8), washed(ne), 12));
  CHECK(Near(img.at<cv::Vec3b>(c.y + 8, c.x - 8), washed(sw), 12));
  CHECK(Near(img.at<cv::Vec3b>(c.y + 8, c.x + 8), washed(se), 12));
  // The tracks are 120 m apart and the photo 300 m wide: it ends 90 m out from each, and
  // the panel (wider than tall, equal aspect) shows white beyond.
  const double px_per_m = (right.centroid().x - left.centroid().x) / 120.0;
  const int photo_edge = c.x + static_cast<int>(std::lround(150.0 * px_per_m));
  CHECK(Near(img.at<cv::Vec3b>(c.y + 20, photo_edge - 4), washed(se), 12));
  CHECK(img.at<cv::Vec3b>(c.y + 20, photo_edge + 4) == cv::Vec3b(255, 255, 255));

  SECTION("a flyaway 1000 km out: the photo shrinks to a speck, the tracks still drawn") {
    TrialsReportTrial away = Trial(2, false, 1e6);
    away.track_W = Line({60, 100}, {1e6, 1e6}, 4);
    in.trials.push_back(away);
    const cv::Mat far = WriteAndRead(in, dir.File("far.png"));
    CHECK(Find(far, inner, kFailure).points.size() > 200);
    CHECK(Find(far, inner, washed(nw), false, 12).points.size() < 50);
  }
  SECTION("a missing orthophoto leaves the tracks on white, no error") {
    in.shared_world->orthophoto.image = dir.File("missing.png");
    const cv::Mat plain = WriteAndRead(in, dir.File("plain.png"));
    CHECK(Find(plain, inner, washed(nw), false, 12).points.empty());
    CHECK(Find(plain, inner, kSuccess).points.size() > 300);
  }
}

TEST_CASE("Trials report: outliers are clipped, NaN errors skipped, the CDF and scatter drawn",
          "[rig][trials][report]") {
  TempDir dir("stats");
  TrialsReportInput in;
  in.success_radius_m = 5.0;
  in.parameter_name = "wind_speed_mps";
  // 50 successes with errors 0..10 m (uniform), landing on a spiral, parameter = error.
  for (int i = 0; i < 50; ++i) {
    const double e = 10.0 * i / 49.0;
    TrialsReportTrial t = Trial(i, e <= 5.0, e);
    const double a = 0.5 * i;
    t.landing_H = Eigen::Vector2d(e * std::cos(a), e * std::sin(a));
    t.parameter = e;
    t.track_W = Line({0, 0}, {100, 0}, 2);
    in.trials.push_back(t);
  }
  SECTION("CDF: the steps and the R95 line where they belong") {
    const cv::Mat img = WriteAndRead(in, dir.File("cdf.png"));
    // Errors 0..10 m, R95 = 9.5 m: the axis runs 0 .. 10.5 m (max error + 5 %), fraction 0 .. 1.05.
    cv::Mat scratch(1, 1, CV_8UC3);
    const rig::PlotAxes cdf(scratch, kPanelArea[2], 0.0, 10.5, 0.0, 1.05);
    const cv::Rect inner = Inner(kPanelArea[2]);
    const Blob steps = Find(img, inner, kCdf, false);
    REQUIRE(steps.points.size() > 300);
    // At 5.0 m the CDF is 25/50 (the 25th error is 4.90 m, the 26th 5.10 m).
    const int col = static_cast<int>(std::lround(cdf.ToPixel(5.0, 0.0).x));
    const double row_half = cdf.ToPixel(5.0, 0.5).y;
    std::vector<int> rows;
    for (const cv::Point& p : steps.points) {
      if (p.x == col) rows.push_back(p.y);
    }
    REQUIRE(!rows.empty());
    for (int r : rows) CHECK(std::abs(r - row_half) <= 3.0);
    // Rising: the left end at 0, the right end at 1.
    const cv::Rect box = steps.box();
    CHECK(std::abs(box.y - cdf.ToPixel(0.0, 1.0).y) <= 3.0);
    CHECK(std::abs(box.y + box.height - cdf.ToPixel(0.0, 0.0).y) <= 3.0);
    // The R95 line, vertical at 9.5 m.
    const Blob r95 = Find(img, inner, kR95, false, 30);
    REQUIRE(r95.points.size() > 200);
    std::vector<int> cols;
    for (const cv::Point& p : r95.points) cols.push_back(p.x);
    std::nth_element(cols.begin(), cols.begin() + static_cast<long>(cols.size() / 2), cols.end());
    CHECK(std::abs(cols[cols.size() / 2] - cdf.ToPixel(9.5, 0.0).x) <= 2.0);
    // Scatter vs the parameter (error = parameter): a rising diagonal of successes, then failures.
    const cv::Rect inner4 = Inner(kPanelArea[3]);
    const Blob ok = Find(img, inner4, kSuccess), bad = Find(img, inner4, kFailure);
    REQUIRE(ok.points.size() > 100);
    REQUIRE(bad.points.size() > 100);
    CHECK(ok.centroid().x < bad.centroid().x);
    CHECK(ok.centroid().y > bad.centroid().y);  // larger errors higher up
  }

  SECTION("a huge outlier does not squash the landings; NaN errors are skipped") {
    TrialsReportTrial far = Trial(50, false, 1e6);
    far.landing_H = Eigen::Vector2d(1e6, 0.0);
    far.parameter = 5.0;
    TrialsReportTrial broken = Trial(51, false, std::numeric_limits<double>::quiet_NaN());
    broken.outcome = "error";
    broken.landing_H = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    in.trials.push_back(far);
    in.trials.push_back(broken);
    const cv::Mat img = WriteAndRead(in, dir.File("outlier.png"));
    const cv::Rect inner2 = Inner(kPanelArea[1]);
    // Landings within 10 m keep most of the panel (the clip is 1.5 x the 95th percentile).
    const Blob landed = Find(img, inner2, kSuccess);
    REQUIRE(landed.points.size() > 100);
    INFO("successful landings span " << landed.box());
    CHECK(landed.box().height > inner2.height / 4);
    // The outlier (and the failures beyond 5 m) sit on the panel; the far one on its right border.
    const Blob failed = Find(img, inner2, kFailure);
    REQUIRE(!failed.points.empty());
    CHECK(failed.box().x + failed.box().width >= inner2.x + inner2.width - 10);
    // The CDF still spans the panel and the picture is drawn.
    CHECK(Find(img, Inner(kPanelArea[2]), kCdf, false).points.size() > 300);
  }
}

TEST_CASE("Trials report: zero trials give a 'no trials' picture", "[rig][trials][report]") {
  TempDir dir("empty");
  TrialsReportInput in;
  in.title = "nothing";
  cv::Mat img;
  REQUIRE_NOTHROW(img = WriteAndRead(in, dir.File("report.png")));
  // Text in the middle, nothing coloured.
  cv::Mat grey;
  cv::cvtColor(img(cv::Rect(500, 450, 600, 300)), grey, cv::COLOR_BGR2GRAY);
  CHECK(cv::countNonZero(grey < 128) > 200);
  CHECK(Find(img, cv::Rect(0, 0, 1600, 1200), kSuccess, false).points.empty());
}

TEST_CASE("Trials report: the same input gives the same bytes", "[rig][trials][report]") {
  TempDir dir("same");
  TrialsReportInput in;
  for (int i = 0; i < 5; ++i) {
    TrialsReportTrial t = Trial(i, i % 2 == 0, 1.0 + i);
    t.track_W = Line({0, 0}, {10.0 * i, 50.0}, 10);
    in.trials.push_back(t);
  }
  WriteTrialsReport(in, dir.File("a.png"));
  WriteTrialsReport(in, dir.File("b.png"));
  CHECK(Bytes(dir.File("a.png")) == Bytes(dir.File("b.png")));
}

TEST_CASE("Trials report: an unwritable path throws", "[rig][trials][report]") {
  TempDir dir("unwritable");
  TrialsReportInput in;
  in.trials.push_back(Trial(0, true, 1.0));
  CHECK_THROWS_AS(WriteTrialsReport(in, "/nonexistent-boomerang-dir/sub/report.png"), std::runtime_error);
  CHECK_THROWS_AS(WriteTrialsReport(in, dir.File("")), std::runtime_error);  // a directory
  CHECK_THROWS_AS(WriteTrialsReport(TrialsReportInput{}, "/nonexistent-boomerang-dir/report.png"), std::runtime_error);
}

}  // namespace
}  // namespace boomerang::tools::trials

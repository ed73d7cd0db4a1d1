// Renderer tests. They need EGL; where no EGL context can be made they fail (the
// Renderer constructor throws), they do not skip.
#include "render/renderer.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <thread>

#include "render/bare_quad.h"
#include "render/egl_context.h"
#include "render/input_error.h"
#include "test_worlds.h"

using namespace boomerang::render;
using boomerang::render::testing::MakeSyntheticOrtho;

namespace {

const std::vector<Eigen::Vector2d> kDots = {{0, 0},   {6, 4},   {-8, 5},  {10, -6}, {-11, -7},
                                            {13, 2},  {-3, 9},  {2, -9},  {-14, 1}, {8, 8},
                                            {-7, -2}, {15, -8}, {-15, 8}, {4, 1.5}, {11.5, 6.5}};

Scene SceneAt(const CameraModel& cam, const Eigen::Isometry3d& X_WB, bool distortion = true) {
  Scene s;
  s.X_WC.push_back(cam.CameraPose(X_WB));
  s.distortion = distortion;
  return s;
}

// Intensity-weighted centroid of the bright dot near `guess` (grey image).
Eigen::Vector2d DotCentroid(const cv::Mat& bgr, const Eigen::Vector2d& guess) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const int r = 7;
  const int x0 = static_cast<int>(std::lround(guess.x())), y0 = static_cast<int>(std::lround(guess.y()));
  std::vector<int> ring;
  for (int y = y0 - r; y <= y0 + r; ++y) {
    for (int x = x0 - r; x <= x0 + r; ++x) {
      if (std::abs(x - x0) == r || std::abs(y - y0) == r) ring.push_back(grey.at<unsigned char>(y, x));
    }
  }
  std::sort(ring.begin(), ring.end());
  const double bg = ring[ring.size() / 2] + 6.0;
  double sw = 0, sx = 0, sy = 0;
  for (int y = y0 - r; y <= y0 + r; ++y) {
    for (int x = x0 - r; x <= x0 + r; ++x) {
      const double w = std::max(0.0, grey.at<unsigned char>(y, x) - bg);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  return sw > 0 ? Eigen::Vector2d(sx / sw, sy / sw) : Eigen::Vector2d(-1e9, -1e9);
}

std::shared_ptr<const World> SyntheticWorld(bool textured = true, int fill = 0) {
  return World::FromOrthophoto(MakeSyntheticOrtho(kDots, textured).orthophoto, fill);
}
// Flat grey 60, no dots.
std::shared_ptr<const World> FlatWorld(int fill = 0) {
  return World::FromOrthophoto(MakeSyntheticOrtho({}, false).orthophoto, fill);
}

// Body pose of the geometry tests: 25 m up, a little roll and pitch, yawed.
const Eigen::Isometry3d kGeomPose = PoseFromXyzRpy(0.4, -0.3, 25.0, 0.04, -0.03, 0.5);

double MaxAbsDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

}  // namespace

TEST_CASE("The renderer names its EGL backend", "[render][renderer]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, SyntheticWorld());
  CHECK(EglInitialised());
  CHECK_FALSE(SetSoftwareRasterizerThreads(1));  // too late once EGL is up
  INFO(r.backend_name());
  CHECK(r.backend_name().find("EGL") == 0);
  CHECK(r.texture_tiles() == 1);
  const cv::Mat img = r.Render(SceneAt(cam, kGeomPose));
  CHECK(img.type() == CV_8UC3);
  CHECK(img.cols == 640);
  CHECK(img.rows == 480);
}

TEST_CASE("Pinhole: a landmark lands where the model says, within 0.5 px", "[render][renderer][geometry]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, SyntheticWorld());
  const Scene scene = SceneAt(cam, kGeomPose, false);
  const cv::Mat img = r.Render(scene);
  int tested = 0;
  double worst = 0.0;
  for (const Eigen::Vector2d& d : kDots) {
    const auto px = cam.Project(scene.X_WC[0], Eigen::Vector3d(d.x(), d.y(), 0.0), false);
    if (!px || px->x() < 10 || px->y() < 10 || px->x() > 629 || px->y() > 469) continue;
    const Eigen::Vector2d c = DotCentroid(img, *px);
    worst = std::max(worst, (c - *px).norm());
    ++tested;
  }
  CHECK(tested >= 10);
  CHECK(worst < 0.5);
  WARN("pinhole landmark error, worst of " << tested << ": " << worst << " px");
}

TEST_CASE("Distorted: a landmark lands where cv::projectPoints says, within 0.5 px", "[render][renderer][geometry]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, SyntheticWorld());
  const Scene scene = SceneAt(cam, kGeomPose, true);
  const cv::Mat img = r.Render(scene);
  const Eigen::Isometry3d X_CW = scene.X_WC[0].inverse();
  std::vector<cv::Point3d> pts;
  for (const Eigen::Vector2d& d : kDots) {
    const Eigen::Vector3d p_C = X_CW * Eigen::Vector3d(d.x(), d.y(), 0.0);
    pts.emplace_back(p_C.x(), p_C.y(), p_C.z());
  }
  std::vector<cv::Point2d> px;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(cam.CameraMatrix()), cam.DistCoeffs(), px);
  int tested = 0, near_corner = 0;
  double worst = 0.0;
  for (const cv::Point2d& p : px) {
    if (p.x < 10 || p.y < 10 || p.x > 629 || p.y > 469) continue;
    const Eigen::Vector2d c = DotCentroid(img, Eigen::Vector2d(p.x, p.y));
    worst = std::max(worst, (c - Eigen::Vector2d(p.x, p.y)).norm());
    ++tested;
    if (std::hypot(p.x - cam.cx(), p.y - cam.cy()) > 250) ++near_corner;
  }
  CHECK(tested >= 10);
  CHECK(near_corner >= 2);  // where the distortion is large
  CHECK(worst < 0.5);
  WARN("distorted landmark error, worst of " << tested << ": " << worst << " px");
  // And the distortion is really there: the pinhole frame differs.
  CHECK(MaxAbsDiff(img, r.Render(SceneAt(cam, kGeomPose, false))) > 50);
}

TEST_CASE("The same pose renders to identical bytes", "[render][renderer][determinism]") {
  const CameraModel cam{CameraParams{}};
  const auto world = SyntheticWorld();
  Renderer a(cam, world);
  Renderer b(cam, world);
  const Scene s = SceneAt(cam, kGeomPose);
  const cv::Mat first = a.Render(s);
  a.Render(SceneAt(cam, PoseFromXyzRpy(3, 3, 40, 0, 0, 2)));  // something else in between
  CHECK(MaxAbsDiff(first, a.Render(s)) == 0.0);
  CHECK(MaxAbsDiff(first, b.Render(s)) == 0.0);
}

TEST_CASE("Rays that miss the world get the fill grey", "[render][renderer][fill]") {
  const CameraModel cam{CameraParams{}};
  const int fill = 77;
  Renderer r(cam, FlatWorld(fill));  // flat grey 60 inside
  SECTION("outside the extent") {
    const Scene s = SceneAt(cam, PoseFromXyzRpy(25.0, 0.0, 20.0, 0, 0, 0), true);  // over the east edge
    const cv::Mat img = r.Render(s);
    int outside = 0, inside = 0;
    for (int v = 0; v < img.rows; v += 3) {
      for (int u = 0; u < img.cols; u += 3) {
        const Eigen::Vector2d ray = *cam.PixelToRay(Eigen::Vector2d(u, v));
        const Eigen::Vector3d d = s.X_WC[0].linear() * Eigen::Vector3d(ray.x(), ray.y(), 1.0);
        const Eigen::Vector3d g = s.X_WC[0].translation() - s.X_WC[0].translation().z() / d.z() * d;
        const cv::Vec3b px = img.at<cv::Vec3b>(v, u);
        if (g.x() > 25.0 + 0.2) {
          CHECK(px == cv::Vec3b(fill, fill, fill));
          ++outside;
        } else if (g.x() < 25.0 - 0.2) {
          CHECK(px == cv::Vec3b(60, 60, 60));
          ++inside;
        }
      }
    }
    CHECK(outside > 5000);
    CHECK(inside > 5000);
  }
  SECTION("above the horizon") {
    const cv::Mat img = r.Render(SceneAt(cam, PoseFromXyzRpy(0, 0, 10.0, 0, -1.2, 0)));  // nose up
    for (int u = 0; u < img.cols; u += 5) {
      CHECK(img.at<cv::Vec3b>(0, u) == cv::Vec3b(fill, fill, fill));
      CHECK(img.at<cv::Vec3b>(img.rows - 1, u) == cv::Vec3b(60, 60, 60));
    }
  }
  SECTION("below the ground") {
    const cv::Mat img = r.Render(SceneAt(cam, PoseFromXyzRpy(0, 0, -1.0, 0, 0, 0)));
    CHECK(cv::countNonZero(img.reshape(1) != fill) == 0);
  }
}

TEST_CASE("A tiled texture renders like the untiled one (within 1 grey level)", "[render][renderer][tiling]") {
  const CameraModel cam{CameraParams{}};
  const auto world = SyntheticWorld();
  Renderer whole(cam, world);
  RendererOptions opt;
  opt.max_texture_size = 384;  // 1024 x 832 padded -> 4 x 4 tiles of 256 + 2 x 64
  Renderer tiled(cam, world, opt);
  REQUIRE(whole.texture_tiles() == 1);
  REQUIRE(tiled.texture_tiles() == 16);
  for (const Eigen::Isometry3d& pose :
       {kGeomPose, PoseFromXyzRpy(-2, 1, 80, 0, 0, 0.3), PoseFromXyzRpy(20, -15, 30, 0.3, 0.2, -1.0)}) {
    const Scene s = SceneAt(cam, pose);
    const cv::Mat a = whole.Render(s);
    const cv::Mat b = tiled.Render(s);
    CHECK(MaxAbsDiff(a, b) <= 1.0);
    CHECK(cv::norm(a, cv::NORM_L1) > 0.0);
  }
}

TEST_CASE("Mono output is the luma of the colour frame", "[render][renderer]") {
  CameraParams p;
  const CameraModel colour(p);
  p.mono = true;
  const CameraModel mono(p);
  const auto world = SyntheticWorld();
  Renderer rc(colour, world), rm(mono, world);
  const cv::Mat c = rc.Render(SceneAt(colour, kGeomPose));
  const cv::Mat m = rm.Render(SceneAt(mono, kGeomPose));
  REQUIRE(m.type() == CV_8UC1);
  cv::Mat grey;
  cv::cvtColor(c, grey, cv::COLOR_BGR2GRAY);
  CHECK(MaxAbsDiff(grey, m) <= 1.0);
}

TEST_CASE("Gain and seeded sensor noise", "[render][renderer][noise]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, FlatWorld());
  Scene s = SceneAt(cam, PoseFromXyzRpy(0, 0, 20, 0, 0, 0));  // all of the frame on the flat grey
  s.gain = 0.5;
  CHECK(cv::mean(r.Render(s))[0] == Approx(30.0).margin(0.6));
  s.gain = 1.0;
  s.noise_sigma = 4.0;
  s.noise_seed = 123;
  const cv::Mat n1 = r.Render(s);
  CHECK(MaxAbsDiff(n1, r.Render(s)) == 0.0);
  cv::Mat diff;
  n1.convertTo(diff, CV_32F, 1.0, -60.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  CHECK(std::abs(mean[0]) < 0.1);
  CHECK(sd[0] == Approx(4.0).epsilon(0.05));
  s.noise_seed = 124;
  CHECK(MaxAbsDiff(n1, r.Render(s)) > 5.0);
}

namespace {
cv::Mat Grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}
}  // namespace

TEST_CASE("Contrast stretches the grey about mid-grey after the gain", "[render][renderer][contrast]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, SyntheticWorld());
  Scene s = SceneAt(cam, kGeomPose);
  // The textured ground is grey 40-90: a gain puts its mean at mid-grey, where contrast
  // keeps the mean and clips little.
  s.gain = 127.5 / cv::mean(Grey(r.Render(s)))[0];
  const cv::Mat c1 = r.Render(s);
  s.contrast = 2.0;
  const cv::Mat c2 = r.Render(s);
  cv::Scalar m1, sd1, m2, sd2;
  cv::meanStdDev(Grey(c1), m1, sd1);
  cv::meanStdDev(Grey(c2), m2, sd2);
  INFO("contrast 1: mean " << m1[0] << " sd " << sd1[0] << "; contrast 2: mean " << m2[0] << " sd " << sd2[0]);
  CHECK(sd1[0] > 5.0);
  CHECK(sd2[0] > 1.7 * sd1[0]);
  CHECK(std::abs(m2[0] - m1[0]) < 3.0);
  // Per value: out = clamp(2 (in - 127.5) + 127.5, 0, 255), within the rounding of both.
  cv::Mat a, b;
  c1.reshape(1).convertTo(a, CV_32F);
  c2.reshape(1).convertTo(b, CV_32F);
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < a.rows; ++i) {
    for (int j = 0; j < a.cols; ++j) {
      const float in = a.at<float>(i, j);
      if (in >= 255.0f) continue;  // saturated by the gain: the true input is unknown
      worst = std::max(worst, std::abs(b.at<float>(i, j) - std::clamp(2.0 * in - 127.5, 0.0, 255.0)));
      ++checked;
    }
  }
  CHECK(static_cast<std::size_t>(checked) > a.total() / 2);
  CHECK(worst <= 1.5);
  // Contrast below 1 flattens.
  s.contrast = 0.5;
  cv::Scalar mh, sdh;
  cv::meanStdDev(Grey(r.Render(s)), mh, sdh);
  CHECK(sdh[0] < 0.6 * sd1[0]);
  CHECK(std::abs(mh[0] - m1[0]) < 3.0);
}

TEST_CASE("Contrast 1 renders the bytes of a frame without it", "[render][renderer][contrast]") {
  CameraParams p;
  p.noise_sigma = 3.0;
  const CameraModel cam(p);
  const auto world = SyntheticWorld();
  BodyState body;
  body.X_WB = kGeomPose;
  body.w_WB_B = Eigen::Vector3d(0, 0, 2.0);
  boomerang::Rng rng_a(5), rng_b(5);
  Scene plain = MakeScene(cam, body, rng_a);  // contrast left at its default
  plain.gain = 1.3;
  Renderer fresh(cam, world);
  const cv::Mat expected = fresh.Render(plain);
  // A renderer that drew contrast 2 first, then the same frame with contrast set to 1.
  Renderer used(cam, world);
  Scene s = plain;
  s.contrast = 2.0;
  CHECK(MaxAbsDiff(expected, used.Render(s)) > 10.0);
  s.contrast = 1.0;
  CHECK(MaxAbsDiff(expected, used.Render(s)) == 0.0);
  // The same through the camera's params, sharp and motion-blurred.
  p.contrast = 1.0;
  const CameraModel cam1(p);
  Scene via_params = MakeScene(cam1, body, rng_b);
  via_params.gain = 1.3;
  CHECK(MaxAbsDiff(expected, Renderer(cam1, world).Render(via_params)) == 0.0);
  p.exposure_time_s = 0.02;
  p.blur_samples = 6;
  const CameraModel blur_cam(p);
  boomerang::Rng rng_c(9);
  Scene blurred = MakeScene(blur_cam, body, rng_c);
  REQUIRE(blurred.X_WC.size() == 6);
  Renderer blur_r(blur_cam, world);
  const cv::Mat blur_default = blur_r.Render(blurred);
  blurred.contrast = 2.0;
  CHECK(MaxAbsDiff(blur_default, blur_r.Render(blurred)) > 10.0);
  blurred.contrast = 1.0;
  CHECK(MaxAbsDiff(blur_default, blur_r.Render(blurred)) == 0.0);
}

TEST_CASE("Gain, contrast and noise apply in the same order sharp and motion-blurred", "[render][renderer][contrast]") {
  CameraParams p;
  p.exposure_gain = 2.0;  // flat grey 60 -> 120
  p.contrast = 2.0;       // -> 112.5
  p.noise_sigma = 4.0;    // after the contrast: sigma stays 4
  p.exposure_time_s = 0.02;
  p.blur_samples = 4;
  const CameraModel blur_cam(p);
  p.exposure_time_s = 0.0;
  const CameraModel sharp_cam(p);
  BodyState body;
  body.X_WB = PoseFromXyzRpy(0, 0, 20, 0, 0, 0);  // all of the frame on the flat grey
  boomerang::Rng rng_a(4), rng_b(4);
  const Scene sharp = MakeScene(sharp_cam, body, rng_a);
  const Scene blurred = MakeScene(blur_cam, body, rng_b);
  REQUIRE(blurred.X_WC.size() == 4);
  REQUIRE(sharp.noise_seed == blurred.noise_seed);
  const auto world = FlatWorld();
  const cv::Mat a = Renderer(sharp_cam, world).Render(sharp);
  const cv::Mat b = Renderer(blur_cam, world).Render(blurred);
  for (const cv::Mat& img : {a, b}) {
    cv::Scalar mean, sd;
    cv::meanStdDev(img.reshape(1), mean, sd);
    CHECK(mean[0] == Approx(112.5).margin(0.3));
    CHECK(sd[0] == Approx(4.0).epsilon(0.05));
  }
  CHECK(MaxAbsDiff(a, b) <= 1.0);
  // Mono: the luma of the contrasted colour frame (luma after contrast, in both passes).
  p.noise_sigma = 0.0;
  const CameraModel colour(p);
  p.mono = true;
  const CameraModel mono(p);
  p.exposure_time_s = 0.02;
  const CameraModel mono_blur(p);
  const auto textured = SyntheticWorld();
  Scene s = SceneAt(colour, kGeomPose);
  s.gain = 2.0;
  s.contrast = 2.0;
  const cv::Mat c = Renderer(colour, textured).Render(s);
  const cv::Mat m = Renderer(mono, textured).Render(s);
  REQUIRE(m.type() == CV_8UC1);
  CHECK(MaxAbsDiff(Grey(c), m) <= 1.0);
  Scene sb = s;
  sb.X_WC.assign(4, s.X_WC[0]);  // a still body: four equal sub-frames
  CHECK(MaxAbsDiff(m, Renderer(mono_blur, textured).Render(sb)) <= 1.0);
}

TEST_CASE("Generated world: contrast applies in the zone passes", "[render][renderer][generated][contrast]") {
  CameraParams p;
  p.width = 160;
  p.height = 120;
  const CameraModel cam(p);
  Renderer r(cam, World::Generated(GeneratedWorldParams{}));
  Scene s = SceneAt(cam, PoseFromXyzRpy(130, -270, 90, 0.02, 0.01, 0.4));
  const cv::Mat plain = r.Render(s);
  s.contrast = 1.8;
  const cv::Mat stretched = r.Render(s);
  s.contrast = 1.0;
  CHECK(MaxAbsDiff(plain, r.Render(s)) == 0.0);
  cv::Scalar m1, sd1, m2, sd2;
  cv::meanStdDev(Grey(plain), m1, sd1);
  cv::meanStdDev(Grey(stretched), m2, sd2);
  INFO("mean " << m1[0] << " -> " << m2[0] << ", sd " << sd1[0] << " -> " << sd2[0]);
  CHECK(sd2[0] > 1.3 * sd1[0]);
  // Every value follows the formula (clipped), within the rounding of both: no zone pass missed it.
  cv::Mat a, b;
  plain.reshape(1).convertTo(a, CV_32F);
  stretched.reshape(1).convertTo(b, CV_32F);
  const cv::Mat expected = (a - 127.5f) * 1.8f + 127.5f;
  const cv::Mat clipped = cv::max(cv::min(expected, 255.0f), 0.0f);
  CHECK(cv::norm(clipped, b, cv::NORM_INF) <= 1.5);
}

TEST_CASE("The renderer rejects a scene's contrast <= 0 or not finite", "[render][renderer][contrast]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, FlatWorld());
  Scene s = SceneAt(cam, PoseFromXyzRpy(0, 0, 20, 0, 0, 0));
  for (double bad : {0.0, -2.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    s.contrast = bad;
    INFO(bad);
    try {
      r.Render(s);
      FAIL("no error");
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find("contrast") != std::string::npos);
    }
  }
}

TEST_CASE("Motion blur averages sub-frames along the body's motion", "[render][renderer][blur]") {
  CameraParams p;
  p.exposure_time_s = 0.02;
  p.blur_samples = 8;
  const CameraModel cam(p);
  Renderer r(cam, SyntheticWorld());
  boomerang::Rng rng(3);
  BodyState still;
  still.X_WB = kGeomPose;
  const cv::Mat sharp = r.Render(SceneAt(cam, kGeomPose));
  const Scene blur_still = MakeScene(cam, still, rng);
  REQUIRE(blur_still.X_WC.size() == 8);
  CHECK(MaxAbsDiff(sharp, r.Render(blur_still)) <= 1.0);
  BodyState turning = still;
  turning.w_WB_B = Eigen::Vector3d(0, 0, 3.0);  // 0.06 rad during the exposure
  const cv::Mat blurred = r.Render(MakeScene(cam, turning, rng));
  auto sharpness = [](const cv::Mat& img) {
    cv::Mat g, lap;
    cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
    cv::Laplacian(g, lap, CV_32F);
    cv::Scalar m, sd;
    cv::meanStdDev(lap, m, sd);
    return sd[0];
  };
  CHECK(sharpness(blurred) < 0.8 * sharpness(sharp));
}

TEST_CASE("Renderers render in parallel threads, and a renderer can change threads", "[render][renderer][threads]") {
  const CameraModel cam{CameraParams{}};
  const auto world = SyntheticWorld();
  const Scene s = SceneAt(cam, kGeomPose);
  Renderer main_r(cam, world);
  const cv::Mat expected = main_r.Render(s);
  cv::Mat out1, out2;
  std::thread t1([&] {
    Renderer r(cam, world);
    for (int i = 0; i < 5; ++i) r.Render(s, out1);
  });
  std::thread t2([&] {
    Renderer r(cam, world);
    for (int i = 0; i < 5; ++i) r.Render(s, out2);
  });
  t1.join();
  t2.join();
  CHECK(MaxAbsDiff(expected, out1) == 0.0);
  CHECK(MaxAbsDiff(expected, out2) == 0.0);
  main_r.Release();
  cv::Mat moved;
  std::thread t3([&] {
    main_r.Render(s, moved);
    main_r.Release();
  });
  t3.join();
  CHECK(MaxAbsDiff(expected, moved) == 0.0);
}

TEST_CASE("The bare-quad baseline draws the same texture", "[render][renderer][bench]") {
  const CameraModel cam{CameraParams{}};
  const auto world = SyntheticWorld();
  BareQuad quad(world, cam.width(), cam.height());
  Renderer r(cam, world);
  cv::Mat q;
  quad.Render(0.0, 0.0, 25.0 / cam.fx(), q);
  // A nadir pinhole frame over the same point, yaw chosen so that image up is north.
  const cv::Mat img = r.Render(SceneAt(cam, PoseFromXyzRpy(0, 0, 25.0, 0, 0, M_PI / 2), false));
  cv::Mat a, b;
  cv::cvtColor(q, a, cv::COLOR_BGR2GRAY);
  cv::cvtColor(img, b, cv::COLOR_BGR2GRAY);
  CHECK(cv::mean(cv::abs(a - b))[0] < 1.0);
}

TEST_CASE("A missing orthophoto is an input error naming the file", "[render][renderer]") {
  WorldParams wp;
  wp.type = WorldParams::Type::kOrthophoto;
  wp.orthophoto.image = "/nonexistent/ground.jpg";
  try {
    World::Load(wp);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/ground.jpg: orthophoto image not found");
  }
}

TEST_CASE("Generated world: deterministic from the seed", "[render][renderer][generated]") {
  const CameraModel cam{CameraParams{}};
  GeneratedWorldParams g;
  g.seed = 11;
  const auto w1 = World::Generated(g);
  g.seed = 12;
  const auto w2 = World::Generated(g);
  Renderer r1(cam, w1), r2(cam, w2);
  const Scene s = SceneAt(cam, PoseFromXyzRpy(130, -270, 90, 0.02, 0.01, 0.4));
  const cv::Mat a = r1.Render(s);
  // The same seed built again gives the same bytes.
  CHECK(MaxAbsDiff(a, Renderer(cam, World::Generated(GeneratedWorldParams{11, 4096.0})).Render(s)) == 0.0);
  // Every pixel is drawn by exactly one zone pass: nothing of a previous frame survives.
  r1.Render(SceneAt(cam, PoseFromXyzRpy(-900, 400, 60, 0, 0, 2.0)));
  CHECK(MaxAbsDiff(a, r1.Render(s)) == 0.0);
  cv::Mat diff;
  cv::absdiff(a, r2.Render(s), diff);
  CHECK(cv::mean(diff)[0] > 5.0);
}

TEST_CASE("Generated world: fill outside its extent", "[render][renderer][generated]") {
  const CameraModel cam{CameraParams{}};
  GeneratedWorldParams g;
  g.size_m = 400.0;
  Renderer r(cam, World::Generated(g, 200));
  const cv::Mat img = r.Render(SceneAt(cam, PoseFromXyzRpy(200.0, 0.0, 50.0, 0, 0, M_PI / 2), false));
  // Yaw 90 deg: image up is north, right is east; the world ends at x = 200 m (the centre column).
  for (int v = 0; v < img.rows; v += 20) {
    CHECK(img.at<cv::Vec3b>(v, 400) == cv::Vec3b(200, 200, 200));
    CHECK(img.at<cv::Vec3b>(v, 200) != cv::Vec3b(200, 200, 200));
  }
}

TEST_CASE("Generated world: ORB finds >= 200 points at 20, 100 and 300 m", "[render][renderer][generated]") {
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, World::Generated(GeneratedWorldParams{}));
  auto orb = cv::ORB::create();
  for (const double altitude : {20.0, 100.0, 300.0}) {
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0, 0), Eigen::Vector2d(700, -300), Eigen::Vector2d(-1200, 900),
                                      Eigen::Vector2d(1500, 1500)}) {
      const cv::Mat img = r.Render(SceneAt(cam, PoseFromXyzRpy(xy.x(), xy.y(), altitude, 0, 0, 0.3)));
      cv::Mat grey;
      cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
      std::vector<cv::KeyPoint> kp;
      orb->detect(grey, kp);
      INFO("altitude " << altitude << " m at (" << xy.x() << ", " << xy.y() << "): " << kp.size() << " ORB points");
      CHECK(kp.size() >= 200);
    }
  }
}

TEST_CASE("llvmpipe's thread count is set before EGL starts", "[render][renderer]") {
  // ctest runs each case in its own process, so EGL is not up yet here.
  if (!EglInitialised()) {
    CHECK(SetSoftwareRasterizerThreads(2));
    CHECK(std::string(std::getenv("LP_NUM_THREADS")) == "2");
  }
  const CameraModel cam{CameraParams{}};
  Renderer r(cam, FlatWorld());
  CHECK(r.Render(SceneAt(cam, PoseFromXyzRpy(0, 0, 20, 0, 0, 0))).at<cv::Vec3b>(240, 320) == cv::Vec3b(60, 60, 60));
  CHECK_FALSE(SetSoftwareRasterizerThreads(1));
}

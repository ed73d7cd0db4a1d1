#include "render/generated_world.h"

#include <catch2/catch.hpp>

using namespace boomerang::render;

TEST_CASE("The generated world's data is a pure function of the seed", "[render][generated]") {
  GeneratedWorldParams p;
  p.seed = 5;
  const GeneratedWorld a(p), b(p);
  CHECK(cv::norm(a.macro_noise(), b.macro_noise(), cv::NORM_INF) == 0.0);
  CHECK(cv::norm(a.detail_noise(), b.detail_noise(), cv::NORM_INF) == 0.0);
  CHECK(a.shader_seed() == b.shader_seed());
  p.seed = 6;
  const GeneratedWorld c(p);
  CHECK(cv::norm(a.detail_noise(), c.detail_noise(), cv::NORM_L1) > 0.0);
  CHECK(a.shader_seed() != c.shader_seed());
}

TEST_CASE("Noise channels are equalised quantiles", "[render][generated]") {
  const GeneratedWorld w{GeneratedWorldParams{}};
  cv::Mat ch;
  cv::extractChannel(w.macro_noise(), ch, 3);
  CHECK(cv::countNonZero(ch < 0.1f) == Approx(0.1 * ch.total()).margin(2));
  double lo = 0, hi = 0;
  cv::minMaxLoc(ch, &lo, &hi);
  CHECK(lo > 0.0);
  CHECK(hi < 1.0);
}

TEST_CASE("The world size is range-checked", "[render][generated]") {
  GeneratedWorldParams p;
  p.size_m = 50.0;
  CHECK_THROWS_AS(GeneratedWorld(p), boomerang::ParamError);
}

#include "physics/bare_bullet.h"

#include <catch2/catch.hpp>

#include "physics/world.h"

using namespace boomerang::physics;

TEST_CASE("BareBullet: the same Bullet world as World, bit for bit", "[physics][bare_bullet]") {
  // With no motor power, no drag and no wind, World adds only zero forces: the two must
  // trace the same trajectory exactly, through the fall and the landing.
  AirframeParams airframe;
  airframe.linear_drag_n_per_mps.setZero();
  airframe.drag_area_m2.setZero();
  const EnvironmentParams env;
  const Eigen::Vector3d p0(2.0, -1.0, 0.5);
  World world(airframe, env, 0.001, boomerang::Rng::Stream(1, "t"), p0, 0.4);
  BareBulletWorld bare(airframe, env, 0.001, p0, 0.4);
  for (int k = 0; k < 1500; ++k) {
    bare.Step();
    REQUIRE(world.Step({0, 0, 0, 0}).p_WB == bare.p_WB());
  }
  CHECK(world.truth().on_ground);
}

TEST_CASE("BareBullet: by default the body falls freely, clear of the ground", "[physics][bare_bullet]") {
  BareBulletWorld bare(AirframeParams{}, EnvironmentParams{}, 0.001);
  const double z0 = bare.p_WB().z();
  for (int k = 0; k < 1000; ++k) bare.Step();
  CHECK(z0 > 1e5);
  CHECK(z0 - bare.p_WB().z() == Approx(0.5 * 9.80665 * 1.0 * 1.001).epsilon(1e-6));
}

TEST_CASE("BareBullet: w_W0 starts the body turning, and it keeps turning", "[physics][bare_bullet]") {
  const Eigen::Vector3d w0(0.05, -0.03, 0.02);
  BareBulletWorld turning(AirframeParams{}, EnvironmentParams{}, 0.001, Eigen::Vector3d(0, 0, 1e6), 0.0, w0);
  BareBulletWorld still(AirframeParams{}, EnvironmentParams{}, 0.001);
  for (int k = 0; k < 1000; ++k) {
    turning.Step();
    still.Step();
  }
  // No damping and no torque: the energy stays, so |w| only trades between the axes
  // (the inertia is not spherical) and stays close to where it started.
  CHECK(turning.w_WB().norm() == Approx(w0.norm()).epsilon(0.05));
  CHECK(still.w_WB().norm() == 0.0);
  CHECK(turning.p_WB().z() == still.p_WB().z());  // the turn does not change the fall
}

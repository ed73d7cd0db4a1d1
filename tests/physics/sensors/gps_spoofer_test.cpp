#include "physics/sensors/gps_spoofer.h"

#include <catch2/catch.hpp>

using namespace boomerang;

namespace {
msgs::GpsFix Fix(double t_s) {
  msgs::GpsFix f;
  f.t_sample = msgs::FromSeconds(t_s);
  f.has_fix = true;
  f.p_W = Eigen::Vector3d(10, 20, 30);
  f.v_W = Eigen::Vector3d(1, 0, 0);
  return f;
}
}  // namespace

TEST_CASE("A spoofer jump moves the reported position from its start time on", "[sensors][spoofer]") {
  physics::GpsSpooferParams p;
  p.enabled = true;
  p.start_time_s = 5.0;
  p.offset_m = Eigen::Vector2d(60, -40);
  const physics::GpsSpoofer s(p);
  CHECK(s.Apply(Fix(4.9)).p_W == Fix(4.9).p_W);
  const msgs::GpsFix after = s.Apply(Fix(5.0));
  CHECK(after.p_W == Eigen::Vector3d(70, -20, 30));
  CHECK(after.v_W == Fix(5.0).v_W);
  CHECK(after.has_fix);
}

TEST_CASE("A spoofer ramp walks off at the matching velocity", "[sensors][spoofer]") {
  physics::GpsSpooferParams p;
  p.enabled = true;
  p.start_time_s = 0.0;
  p.offset_m = Eigen::Vector2d(20, 0);
  p.ramp_s = 10.0;
  const physics::GpsSpoofer s(p);
  const msgs::GpsFix mid = s.Apply(Fix(5.0));
  CHECK(mid.p_W.x() == Approx(20.0));
  CHECK(mid.v_W.x() == Approx(3.0));
  const msgs::GpsFix done = s.Apply(Fix(12.0));
  CHECK(done.p_W.x() == Approx(30.0));
  CHECK(done.v_W.x() == Approx(1.0));
}

TEST_CASE("A disabled spoofer, or a fix without position, passes through", "[sensors][spoofer]") {
  physics::GpsSpooferParams p;
  p.offset_m = Eigen::Vector2d(60, -40);
  CHECK(physics::GpsSpoofer(p).Apply(Fix(100)).p_W == Fix(100).p_W);
  p.enabled = true;
  msgs::GpsFix none = Fix(100);
  none.has_fix = false;
  CHECK(physics::GpsSpoofer(p).Apply(none).p_W == none.p_W);
  p.ramp_s = -1.0;
  CHECK_THROWS_AS(physics::GpsSpoofer(p), boomerang::ParamError);
}

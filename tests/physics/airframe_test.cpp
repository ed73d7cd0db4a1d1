#include "physics/airframe.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace boomerang::physics;

TEST_CASE("Airframe: motor mounts follow the PX4 quad X convention", "[physics][airframe]") {
  AirframeParams airframe;
  const MotorMounts m = MotorMountsFor(airframe);
  const double a = airframe.arm_length_m / std::sqrt(2.0);
  // 0 front-right CCW, 1 rear-left CCW, 2 front-left CW, 3 rear-right CW.
  CHECK(m[0].p_BM.isApprox(Eigen::Vector3d(a, -a, 0)));
  CHECK(m[1].p_BM.isApprox(Eigen::Vector3d(-a, a, 0)));
  CHECK(m[2].p_BM.isApprox(Eigen::Vector3d(a, a, 0)));
  CHECK(m[3].p_BM.isApprox(Eigen::Vector3d(-a, -a, 0)));
  CHECK(m[0].spin_direction == +1);
  CHECK(m[1].spin_direction == +1);
  CHECK(m[2].spin_direction == -1);
  CHECK(m[3].spin_direction == -1);
  for (const MotorMount& mount : m) CHECK(mount.p_BM.norm() == Approx(airframe.arm_length_m));
  CHECK(FrameLayoutFromName("quad_x") == FrameLayout::kQuadX);
  CHECK_FALSE(FrameLayoutFromName("hexa").has_value());
}

TEST_CASE("Airframe: the Phantom defaults hover near 0.707 power with thrust-to-weight 2", "[physics][airframe]") {
  AirframeParams airframe;
  const double g = 9.80665;
  CHECK(ThrustToWeight(airframe, g) == Approx(2.0).epsilon(0.01));
  CHECK(HoverPower(airframe, g) == Approx(std::sqrt(0.5)).epsilon(0.005));
  // Hover power is where the four thrusts carry the weight.
  const double p = HoverPower(airframe, g);
  const double rpm = airframe.motor.max_rpm * p;
  CHECK(4.0 * airframe.motor.thrust_coefficient_n_per_rpm2 * rpm * rpm == Approx(airframe.mass_kg * g));
  // The inertia is physically possible (triangle inequality).
  const Eigen::Vector3d& I = airframe.inertia_kgm2;
  CHECK(I.x() <= I.y() + I.z());
  CHECK(I.y() <= I.x() + I.z());
  CHECK(I.z() <= I.x() + I.y());
}

#include "physics/environment.h"

#include <catch2/catch.hpp>

using namespace boomerang::physics;

TEST_CASE("Environment: wind direction is where it blows from, meteorologically", "[physics][environment]") {
  WindParams wind;
  wind.speed_mps = 5.0;
  wind.direction_from_deg = 0.0;  // a north wind moves the air south
  CHECK(SteadyWind_W(wind).isApprox(Eigen::Vector3d(0, -5, 0)));
  wind.direction_from_deg = 90.0;  // an east wind moves it west
  CHECK(SteadyWind_W(wind).isApprox(Eigen::Vector3d(-5, 0, 0)));
  wind.direction_from_deg = 225.0;  // south-west wind moves it north-east
  const Eigen::Vector3d w = SteadyWind_W(wind);
  CHECK(w.x() == Approx(5.0 / std::sqrt(2.0)));
  CHECK(w.y() == Approx(5.0 / std::sqrt(2.0)));
  CHECK(w.z() == 0.0);
}

TEST_CASE("Environment: ISA density", "[physics][environment]") {
  CHECK(IsaDensity(0.0) == Approx(1.225).epsilon(1e-5));
  CHECK(IsaDensity(1000.0) == Approx(1.1117).epsilon(1e-4));
  CHECK(IsaDensity(3000.0) == Approx(0.9093).epsilon(5e-4));  // table value is at geometric 3000 m
  EnvironmentParams env;
  CHECK(AirDensity(env) == 1.225);
  env.isa_density = true;
  env.ground_altitude_m = 1000.0;
  CHECK(AirDensity(env) == Approx(1.1117).epsilon(1e-4));
}

TEST_CASE("Environment: wind profiles by height", "[physics][environment]") {
  WindParams wind;
  wind.speed_mps = 10.0;
  // Uniform (the default): the same wind at every height.
  CHECK(WindProfileFactor(wind, 0.5) == 1.0);
  CHECK(WindProfileFactor(wind, 300.0) == 1.0);
  // Log law over open ground (z0 = 0.03 m): the reference height gives the reference
  // wind; 110 m gives ln(110/0.03)/ln(10/0.03) = 1.4128 of it; below z0 there is none.
  wind.profile = WindProfile::kLog;
  CHECK(WindProfileFactor(wind, 10.0) == Approx(1.0));
  CHECK(WindProfileFactor(wind, 110.0) == Approx(1.4128).epsilon(1e-4));
  CHECK(WindProfileFactor(wind, 2.0) == Approx(std::log(2.0 / 0.03) / std::log(10.0 / 0.03)));
  CHECK(WindProfileFactor(wind, 0.02) == 0.0);
  // Rougher ground slows the low wind more.
  WindParams rough = wind;
  rough.roughness_m = 0.5;
  CHECK(WindProfileFactor(rough, 2.0) < WindProfileFactor(wind, 2.0));
  // Power law, alpha = 1/7: (110/10)^(1/7) = 1.4085.
  wind.profile = WindProfile::kPower;
  wind.exponent = 1.0 / 7.0;
  CHECK(WindProfileFactor(wind, 110.0) == Approx(1.4085).epsilon(1e-4));
  CHECK(WindProfileFactor(wind, 0.0) == 0.0);
}

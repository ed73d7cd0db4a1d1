// Estimator end to end: messages in time order, initialisation at rest, take-off
// pressure reference, GPS height re-referenced to the take-off point.
#include "nav/estimation/estimator.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/nav/estimation/eskf_test_util.h"

namespace boomerang::nav::test {
namespace {

constexpr double kGroundHeight = 0.15;  // body origin above the ground at rest

// At rest until 5 s, a smooth 10 m climb over 5 s, then hover.
Trajectory Climb(const Eigen::Vector3d& p0, double yaw) {
  const Eigen::Quaterniond q = FromEuler(0, 0, yaw);
  return [p0, q](double t) {
    TruthSample s;
    s.p_W = p0;
    s.q_WB = q;
    if (t > 5.0) {
      const double tau = std::min(t - 5.0, 5.0);
      const double w = kPi / 5.0;
      s.p_W.z() += 5.0 * (1.0 - std::cos(w * tau));
      if (t < 10.0) {
        s.v_W.z() = 5.0 * w * std::sin(w * tau);
        s.a_W.z() = 5.0 * w * w * std::cos(w * tau);
      }
    }
    return s;
  };
}

struct Feed {
  double gps_z_offset_m = 0.0;  // the scenario origin is not at the take-off point
  double gps_latency_s = 0.1;
  bool mag = true;
};

// Feeds IMU 1 kHz, mag and baro 50 Hz, GPS 5 Hz from t to t_end; calls on_step(t) per ms.
template <typename OnStep>
void FeedUntil(Estimator& est, SensorSim& sim, msgs::TimeNs& t, double t_end_s, const Feed& feed, OnStep&& on_step) {
  const msgs::TimeNs dt = 1'000'000;
  const msgs::TimeNs latency = msgs::FromSeconds(feed.gps_latency_s);
  for (; t <= msgs::FromSeconds(t_end_s); t += dt) {
    est.OnImu(sim.Imu(t));
    if (feed.mag && t % 20'000'000 == 0) est.OnMag(sim.Mag(t));
    if (t % 20'000'000 == 10'000'000) est.OnBaro(sim.Baro(t));
    if (t - latency >= 0 && (t - latency) % 200'000'000 == 0) {
      msgs::GpsFix fix = sim.Gps(t - latency);
      fix.p_W.z() += feed.gps_z_offset_m;
      est.OnGps(fix);
    }
    on_step(t);
  }
}

EstimatorParams TestParams(const SensorSimParams& sp) {
  EstimatorParams p;
  p.eskf = MatchedParams(sp);
  p.initial_height_m = kGroundHeight;
  return p;
}

TEST_CASE("Estimator initialises at rest and tracks a climb, z is height above take-off", "[estimator]") {
  SensorSimParams sp;
  sp.mag_declination_rad = 15.0 * kDeg;
  sp.mag_inclination_rad = 67.0 * kDeg;
  sp.gyro_bias = Eigen::Vector3d(0.003, 0.002, -0.004);
  SensorSim sim(Climb(Eigen::Vector3d(120.0, -40.0, kGroundHeight), 1.0), sp, 21);
  Estimator est(TestParams(sp));
  Feed feed;
  feed.gps_z_offset_m = 87.0;  // GPS z is relative to the scenario origin, 87 m below the field
  msgs::TimeNs t = 0;
  FeedUntil(est, sim, t, 0.99, feed, [](msgs::TimeNs) {});
  CHECK_FALSE(est.initialized());
  CHECK_FALSE(est.Estimate().position_valid);
  CHECK(est.Estimate().t_sample == msgs::FromSeconds(0.99));

  est.SetStationary(true);  // the mission knows it is on the ground
  double max_ground_z_error = 0.0;
  FeedUntil(est, sim, t, 4.9, feed, [&](msgs::TimeNs now) {
    if (est.initialized() && now > msgs::FromSeconds(1.5))
      max_ground_z_error = std::max(max_ground_z_error, std::abs(est.Estimate().p_WB.z() - kGroundHeight));
  });
  REQUIRE(est.initialized());
  CHECK(est.baro().has_reference());
  CHECK(max_ground_z_error < 0.2);
  CHECK(est.eskf().counters().zero_velocity_updates > 50);
  CHECK(est.has_gps_height_offset());
  CHECK(est.gps_height_offset_m() == Approx(87.0).margin(1.5));
  const msgs::NavEstimate on_ground = est.Estimate();
  CHECK(on_ground.position_valid);
  CHECK(std::abs(YawError(on_ground.q_WB, sim.Truth(t).q_WB)) < 2.0 * kDeg);
  CHECK((on_ground.p_WB - sim.Truth(t).p_W).head<2>().norm() < 1.5);

  est.SetStationary(false);  // take-off
  double max_z_error = 0.0;
  FeedUntil(est, sim, t, 20.0, feed, [&](msgs::TimeNs now) {
    max_z_error = std::max(max_z_error, std::abs(est.Estimate().p_WB.z() - sim.Truth(now).p_W.z()));
  });
  const msgs::NavEstimate hover = est.Estimate();
  INFO("max z error " << max_z_error);
  CHECK(max_z_error < 0.5);
  CHECK(hover.p_WB.z() == Approx(10.0 + kGroundHeight).margin(0.3));
  CHECK((hover.p_WB - sim.Truth(t).p_W).head<2>().norm() < 1.5);
  CHECK(hover.v_WB.norm() < 0.2);
  CHECK(est.eskf().counters().baro_accepted > 800);
  CHECK(est.last_gps_result().position == UpdateStatus::kAccepted);
}

TEST_CASE("Estimator restarts the at-rest window when the vehicle is moved", "[estimator]") {
  SensorSimParams sp;
  SensorSim sim(StaticTrajectory(Eigen::Vector3d::Zero(), 0, 0, 0), sp, 22);
  Estimator est(TestParams(sp));
  msgs::TimeNs t = 0;
  for (; t <= msgs::FromSeconds(3.0); t += 1'000'000) {
    msgs::ImuSample imu = sim.Imu(t);
    if (t > msgs::FromSeconds(0.5) && t < msgs::FromSeconds(0.7)) imu.specific_force_B.x() += 4.0;  // a bump
    est.OnImu(imu);
    if (t % 20'000'000 == 0) est.OnMag(sim.Mag(t));
    if (t == msgs::FromSeconds(1.5)) CHECK_FALSE(est.initialized());
  }
  CHECK(est.initialized());
}

TEST_CASE("Estimator initialises without a magnetometer after the timeout", "[estimator]") {
  SensorSimParams sp;
  SensorSim sim(StaticTrajectory(Eigen::Vector3d::Zero(), 0, 0, 0.7), sp, 23);
  EstimatorParams p = TestParams(sp);
  Estimator est(p);
  Feed feed;
  feed.mag = false;
  msgs::TimeNs t = 0;
  FeedUntil(est, sim, t, p.init_duration_s + p.init_mag_timeout_s - 0.01, feed, [](msgs::TimeNs) {});
  CHECK_FALSE(est.initialized());
  FeedUntil(est, sim, t, p.init_duration_s + p.init_mag_timeout_s + 0.01, feed, [](msgs::TimeNs) {});
  REQUIRE(est.initialized());
  const double yaw_var_W =
      (est.eskf().q_WB().toRotationMatrix().row(2) * est.eskf().covariance().block<3, 3>(Eskf::kTheta, Eskf::kTheta) *
       est.eskf().q_WB().toRotationMatrix().row(2).transpose())(0);
  CHECK(std::sqrt(yaw_var_W) == Approx(kPi).epsilon(0.01));
}

}  // namespace
}  // namespace boomerang::nav::test

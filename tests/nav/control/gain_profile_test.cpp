#include "nav/control/gain_profile.h"

#include "nav/control/ptp_autopilot.h"
#include "nav/control/stabiliser.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace boomerang::nav;

namespace {

// A table row as printed: P, D, I.
void RequireRow(const PidParams& p, double kp, double kd, double ki) {
  REQUIRE(p.kp == kp);
  REQUIRE(p.kd == kd);
  REQUIRE(p.ki == ki);
  REQUIRE(p.derivative_mode == DerivativeMode::kPerStep);
  REQUIRE(p.integral_mode == IntegralMode::kPerStep);
  REQUIRE(p.derivative_source == DerivativeSource::kError);
}

}  // namespace

TEST_CASE("Paper profile is Tables 1 and 2 verbatim, per step at 50 Hz", "[gains]") {
  const GainProfile g = PaperGains();
  REQUIRE(g.name == "paper");
  const StabiliserParams& s = g.stabiliser;
  RequireRow(s.roll_rate, 0.01, 10, 0.00000001);  // Table 1's first "Pitch" pair is roll
  RequireRow(s.roll_angle, 0.1, 0, 0);
  RequireRow(s.pitch_rate, 0.01, 10, 0.00000001);
  RequireRow(s.pitch_angle, 0.1, 0, 0);
  RequireRow(s.yaw_rate, 0.1, 200, 0.0);
  RequireRow(s.yaw_angle, 0.1, 0, 0);
  RequireRow(s.height_accel, 0.01, 1, 0.00001);
  RequireRow(s.height_speed, 0.3, 10, 0.000001);
  RequireRow(s.height_position, 0.1, 10, 0.000000001);
  REQUIRE(s.rate_hz == 50.0);
  REQUIRE(s.angle_scale == 180.0 / std::numbers::pi);
  REQUIRE(s.mixer.mode == MixerMode::kAdditive);
  const PtpAutopilotParams& a = g.autopilot;
  for (const PidParams* accel : {&a.north_accel, &a.x_accel}) RequireRow(*accel, 0.01, 1, 0.00001);
  for (const PidParams* speed : {&a.north_speed, &a.x_speed}) RequireRow(*speed, 0.3, 10, 0.000001);
  for (const PidParams* pos : {&a.north_position, &a.x_position}) RequireRow(*pos, 0.1, 10, 0.000000001);
  REQUIRE(a.rate_hz == 50.0);
  // The one addition: the PtP D terms are low-passed at 10 Hz (GNSS-fix jumps); the
  // stabiliser's are not (its inputs are the gyro and the IMU-propagated estimate).
  for (const PidParams* pid :
       {&a.north_position, &a.north_speed, &a.north_accel, &a.x_position, &a.x_speed, &a.x_accel}) {
    REQUIRE(pid->derivative_lpf_hz == 10.0);
  }
  for (const PidParams* pid :
       {&s.roll_rate, &s.pitch_rate, &s.yaw_rate, &s.height_position, &s.height_speed, &s.height_accel}) {
    REQUIRE(pid->derivative_lpf_hz == 0.0);
  }
}

TEST_CASE("Paper PtP: a 5 cm estimate jump does not become a tilt-limit kick", "[gains]") {
  // A GNSS fix moves the estimate by a few centimetres in one step. The per-step D chain
  // (position kd 10, speed kd 10, the accel layer's pass-through) turns 5 cm into ~5 m/s^2;
  // the 10 Hz low-pass keeps the kick well under the 3.6 m/s^2 tilt limit.
  auto max_kick = [](PtpAutopilotParams params) {
    PtpAutopilot ap(params);
    ap.SetDestination(Eigen::Vector3d(0.0, 0.0, 10.0));
    boomerang::msgs::NavEstimate est;
    est.position_valid = true;
    est.p_WB = Eigen::Vector3d(0.0, 0.0, 10.0);
    double kick = 0.0;
    for (int k = 0; k < 40; ++k) {
      if (k == 20) est.p_WB.x() += 0.05;
      ap.Update(est, boomerang::msgs::TimeNs{k * 20'000'000LL});
      if (k >= 20) kick = std::max(kick, ap.accel_command().norm());
    }
    return kick;
  };
  PtpAutopilotParams paper = PaperGains().autopilot;
  const double filtered = max_kick(paper);
  for (PidParams* pid : {&paper.north_position, &paper.north_speed, &paper.north_accel, &paper.x_position,
                         &paper.x_speed, &paper.x_accel}) {
    pid->derivative_lpf_hz = 0.0;
  }
  const double raw = max_kick(paper);
  REQUIRE(raw > 3.0);       // unfiltered: at the tilt limit
  REQUIRE(filtered < 2.0);  // filtered
  REQUIRE(filtered > 0.1);  // but it still reacts
}

TEST_CASE("Tuned profile is SI, per second, at rates that divide 1 kHz", "[gains]") {
  const GainProfile g = TunedGains();
  REQUIRE(g.name == "tuned");
  const StabiliserParams& s = g.stabiliser;
  REQUIRE(std::fmod(1000.0, s.rate_hz) == 0.0);
  REQUIRE(s.rate_hz >= 250.0);
  REQUIRE(std::fmod(1000.0, g.autopilot.rate_hz) == 0.0);
  REQUIRE(s.angle_scale == 1.0);
  REQUIRE(s.rate_scale == 1.0);
  REQUIRE(s.roll_rate.derivative_mode == DerivativeMode::kPerSecond);
  REQUIRE(s.roll_rate.integral_mode == IntegralMode::kPerSecond);
  REQUIRE(s.mixer.mode == MixerMode::kWrench);
  REQUIRE(s.tilt_compensation);
}

TEST_CASE("Profiles by name, and every profile builds valid controllers", "[gains]") {
  for (const std::string& name : GainProfileNames()) {
    const GainProfile g = GainProfileByName(name);
    REQUIRE(g.name == name);
    REQUIRE_NOTHROW(Stabiliser(g.stabiliser));
    REQUIRE_NOTHROW(PtpAutopilot(g.autopilot));
  }
  REQUIRE_THROWS_AS(GainProfileByName("fast"), std::invalid_argument);
  REQUIRE_THROWS_AS(GainProfileByName(""), std::invalid_argument);
}

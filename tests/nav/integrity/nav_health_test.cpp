#include "nav/integrity/nav_health.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "rig/base/rng.h"

using namespace boomerang;
using msgs::NavHealthState;

namespace {
constexpr msgs::TimeNs kStepNs = 10'000'000;  // the autopilot's 100 Hz

// A flight of `seconds` at 100 Hz whose aiding is what `aid(t_s, &in)` says; returns the
// states seen at the end and the first time each non-healthy state appeared.
struct Seen {
  NavHealthState last = NavHealthState::kHealthy;
  double first_degraded_s = -1.0, first_lost_s = -1.0;
  std::string last_reason;
  int changes = 0;
};

template <class Aid>
Seen Fly(nav::NavHealthMonitor& m, double seconds, Aid aid) {
  Seen seen;
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  for (msgs::TimeNs t = 0; t <= static_cast<msgs::TimeNs>(seconds * 1e9); t += kStepNs) {
    in.t = t;
    aid(msgs::ToSeconds(t), &in);
    seen.changes += m.Update(in) ? 1 : 0;
    const msgs::NavHealth& h = m.status();
    if (h.state == NavHealthState::kDegraded && seen.first_degraded_s < 0) seen.first_degraded_s = msgs::ToSeconds(t);
    if (h.state == NavHealthState::kLost && seen.first_lost_s < 0) seen.first_lost_s = msgs::ToSeconds(t);
    seen.last = h.state;
    seen.last_reason = h.reason;
  }
  return seen;
}
}  // namespace

TEST_CASE("Nav health: fixes every frame keep it healthy", "[integrity]") {
  nav::NavHealthMonitor m({});
  const Seen seen = Fly(m, 120.0, [](double t, nav::NavHealthInputs* in) {
    in->position_fixes = static_cast<std::int64_t>(t * 10.0);  // a map fix at 10 Hz
  });
  CHECK(seen.last == NavHealthState::kHealthy);
  CHECK(seen.first_degraded_s < 0);
  CHECK(seen.changes == 0);
}

TEST_CASE("Nav health: no position fix degrades it, no aiding at all loses it", "[integrity]") {
  nav::NavHealthParams p;  // degraded after 10 s without a fix, lost after 90 s without aiding
  nav::NavHealthMonitor m(p);
  const Seen seen = Fly(m, 200.0, [](double t, nav::NavHealthInputs* in) {
    if (t < 50.0) in->position_fixes = static_cast<std::int64_t>(t * 10.0);  // fixes stop at 50 s
  });
  // The last fix counted at 49.9 s: degraded 10 s after it, lost 90 s after it.
  CHECK(seen.first_degraded_s == Approx(59.9).margin(0.02));
  CHECK(seen.first_lost_s == Approx(139.9).margin(0.02));
  CHECK(seen.last == NavHealthState::kLost);
  CHECK_THAT(seen.last_reason, Catch::Contains("no horizontal aiding for"));

  // Odometry alone keeps it from lost (the drift grows linearly, not quadratically) but
  // not from degraded.
  nav::NavHealthMonitor odometry(p);
  const Seen with_odometry = Fly(odometry, 200.0, [](double t, nav::NavHealthInputs* in) {
    if (t < 50.0) in->position_fixes = static_cast<std::int64_t>(t * 10.0);
    in->velocity_fixes = static_cast<std::int64_t>(t * 5.0);
  });
  CHECK(with_odometry.first_degraded_s == Approx(59.9).margin(0.02));
  CHECK(with_odometry.first_lost_s < 0);
  CHECK_THAT(with_odometry.last_reason, Catch::Contains("no position fix for"));
}

TEST_CASE("Nav health: on the ground the clocks wait", "[integrity]") {
  nav::NavHealthMonitor m({});
  nav::NavHealthInputs in;
  in.horizontal_sigma_m = 1.0;
  for (msgs::TimeNs t = 0; t < 300'000'000'000; t += kStepNs) {
    in.t = t;
    in.flying = false;  // no fixes at all, but not flying: nothing to judge
    m.Update(in);
    REQUIRE(m.status().state == NavHealthState::kHealthy);
  }
}

TEST_CASE("Nav health: the filter's own sigma degrades, then loses it", "[integrity]") {
  nav::NavHealthMonitor m({});  // 5 m and 50 m
  const Seen seen = Fly(m, 100.0, [](double t, nav::NavHealthInputs* in) {
    in->position_fixes = static_cast<std::int64_t>(t * 10.0);
    in->horizontal_sigma_m = 1.0 + t;  // a filter whose fixes do not help
  });
  CHECK(seen.first_degraded_s == Approx(4.01).margin(0.011));
  CHECK(seen.first_lost_s == Approx(49.01).margin(0.011));
  CHECK_THAT(seen.last_reason, Catch::Contains("horizontal sigma"));
}

TEST_CASE("Nav health: map fixes inconsistent with the filter", "[integrity]") {
  nav::NavHealthParams p;
  nav::NavHealthMonitor consistent(p), inconsistent(p);
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  for (int i = 0; i < 40; ++i) {
    in.t = static_cast<msgs::TimeNs>(i) * 100'000'000;
    in.position_fixes = i;
    // A consistent fix's NIS averages its 2 degrees of freedom; these alternate 1 and 3.
    consistent.OnMapFixNis(i % 2 ? 1.0 : 3.0);
    inconsistent.OnMapFixNis(i % 2 ? 8.0 : 12.0);
    consistent.Update(in);
    inconsistent.Update(in);
  }
  CHECK(consistent.status().state == NavHealthState::kHealthy);
  CHECK(consistent.map_fix_nis_mean() == Approx(2.0));
  CHECK(inconsistent.status().state == NavHealthState::kDegraded);
  CHECK_THAT(inconsistent.status().reason, Catch::Contains("map fixes inconsistent"));
}

TEST_CASE("Nav health: a stuck sensor is named", "[integrity]") {
  nav::NavHealthParams p;
  p.stuck_samples = 25;
  nav::NavHealthMonitor m(p);
  nav::NavHealthInputs in;
  in.flying = true;
  in.horizontal_sigma_m = 1.0;
  msgs::ImuSample imu;
  msgs::BaroSample baro;
  for (int i = 0; i < 100; ++i) {
    in.t = static_cast<msgs::TimeNs>(i) * 1'000'000;
    in.position_fixes = i;
    imu.specific_force_B = Eigen::Vector3d(0.01 * i, -0.01 * i, 9.81 + 0.001 * i);  // alive, every axis
    imu.w_WB_B = Eigen::Vector3d(1e-4 * i, -1e-4 * i, 2e-4 * i);
    m.OnImu(imu);
    baro.pressure_pa = 99000 + (i % 3);  // alive: quantised, but it moves
    m.OnBaro(baro);
    m.Update(in);
    REQUIRE(m.status().state == NavHealthState::kHealthy);
  }
  for (int i = 0; i < 30; ++i) {
    baro.pressure_pa = 99001;  // frozen
    m.OnBaro(baro);
    imu.specific_force_B += Eigen::Vector3d(0.01, -0.01, 0.001);
    imu.w_WB_B += Eigen::Vector3d(1e-4, -1e-4, 2e-4);
    m.OnImu(imu);
  }
  m.Update(in);
  CHECK(m.status().state == NavHealthState::kDegraded);
  CHECK(m.status().reason == "barometer stuck");
}

namespace {
// One step of a flight with every sensor alive at its rate, 10 ms a step; `sensor`
// may change what each step's samples are before they go in.
struct LiveSensors {
  msgs::ImuSample imu;
  msgs::BaroSample baro;
  msgs::MagSample mag;
  int i = 0;
  void Step(nav::NavHealthMonitor& m, msgs::TimeNs t, bool imu_on = true, bool baro_on = true, bool mag_on = true) {
    ++i;
    imu.t_sample = baro.t_sample = mag.t_sample = t;
    imu.specific_force_B = Eigen::Vector3d(0.01 * (i % 7), -0.01 * (i % 5), 9.81 + 0.001 * (i % 11));
    imu.w_WB_B = Eigen::Vector3d(1e-4 * (i % 13), -1e-4 * (i % 3), 2e-4 * (i % 17));
    baro.pressure_pa = 99000 + static_cast<std::uint32_t>(i % 5);
    mag.field_B = Eigen::Vector3d(2e-5 + 1e-8 * (i % 7), 1e-6 + 1e-9 * (i % 5), -4.5e-5 + 1e-9 * (i % 3));
    if (imu_on) m.OnImu(imu);
    if (baro_on) m.OnBaro(baro);
    if (mag_on) m.OnMag(mag);
  }
};

msgs::VisionFrameReport Frame(msgs::TimeNs t, bool repeated, bool processed, int features, double mean_dn = 100.0) {
  msgs::VisionFrameReport f;
  f.t = t;
  f.repeated = repeated;
  f.processed = processed;
  f.features = features;
  f.mean_dn = mean_dn;
  f.contrast_dn = 40.0;
  return f;
}
// Frames are taken well above the height the camera's checks start at unless told.
constexpr double kHigh = 50.0;

nav::NavHealthInputs Aided(msgs::TimeNs t, bool flying = true) {
  nav::NavHealthInputs in;
  in.t = t;
  in.flying = flying;
  in.horizontal_sigma_m = 1.0;
  in.position_fixes = t / 100'000'000;  // a fix every 0.1 s
  return in;
}
}  // namespace

TEST_CASE("Nav health: one gyro axis stuck, the others alive, is named", "[integrity]") {
  nav::NavHealthMonitor m({});
  LiveSensors live;
  msgs::TimeNs t = 0;
  for (int k = 0; k < 200; ++k, t += kStepNs) {
    live.Step(m, t);
    m.Update(Aided(t));
  }
  REQUIRE(m.status().state == NavHealthState::kHealthy);
  for (int k = 0; k < 30; ++k, t += kStepNs) {
    live.Step(m, t, false);
    msgs::ImuSample frozen_y = live.imu;
    frozen_y.w_WB_B.y() = 0.003;
    m.OnImu(frozen_y);
    m.Update(Aided(t));
  }
  CHECK(m.status().state == NavHealthState::kDegraded);
  CHECK(m.status().checks == msgs::kCheckImuStuck);
  CHECK(m.status().reason == "IMU stuck");
}

TEST_CASE("Nav health: a silent sensor is named, a live one is not", "[integrity]") {
  nav::NavHealthParams p;  // silent after 0.5 s
  nav::NavHealthMonitor m(p);
  LiveSensors live;
  msgs::TimeNs t = 0;
  for (int k = 0; k < 200; ++k, t += kStepNs) {
    live.Step(m, t);
    m.Update(Aided(t));
  }
  REQUIRE(m.status().checks == 0u);
  // The barometer stops: 0.4 s is within its bound, 0.6 s is not.
  for (int k = 0; k < 40; ++k, t += kStepNs) {
    live.Step(m, t, true, false);
    m.Update(Aided(t));
  }
  CHECK(m.status().checks == 0u);
  for (int k = 0; k < 20; ++k, t += kStepNs) {
    live.Step(m, t, true, false);
    m.Update(Aided(t));
  }
  CHECK(m.status().checks == msgs::kCheckBaroSilent);
  CHECK(m.status().reason == "barometer silent");
  // Back: cleared.
  live.Step(m, t);
  m.Update(Aided(t));
  CHECK(m.status().checks == 0u);
  CHECK(m.status().state == NavHealthState::kHealthy);
}

TEST_CASE("Nav health: bias estimates past their bounds", "[integrity]") {
  nav::NavHealthParams p;
  nav::NavHealthMonitor m(p);
  nav::NavHealthInputs in = Aided(0);
  in.gyro_bias_radps = 0.9 * p.gyro_bias_bound_radps;
  in.accel_bias_mps2 = 0.9 * p.accel_bias_bound_mps2;
  m.Update(in);
  CHECK(m.status().checks == 0u);
  in.gyro_bias_radps = 1.1 * p.gyro_bias_bound_radps;
  m.Update(in);
  CHECK(m.status().checks == msgs::kCheckGyroBias);
  in.gyro_bias_radps = 0.0;
  in.accel_bias_mps2 = 1.1 * p.accel_bias_bound_mps2;
  m.Update(in);
  CHECK(m.status().checks == msgs::kCheckAccelBias);
}

TEST_CASE("Nav health: a sensor the filter keeps refusing, a rare refusal is not one", "[integrity]") {
  nav::NavHealthParams p;  // more than 1 refusal a second over a 10 s window
  nav::NavHealthMonitor rare(p), often(p);
  bool rare_tripped = false;
  double often_tripped_s = -1.0;
  for (int k = 0; k <= 6000; ++k) {  // 60 s at 100 Hz
    const msgs::TimeNs t = static_cast<msgs::TimeNs>(k) * kStepNs;
    nav::NavHealthInputs a = Aided(t), b = Aided(t);
    a.baro_refusals = k / 500;  // one every 5 s
    a.gps_refusals = k / 300;   // one every 3 s
    rare.Update(a);
    rare_tripped = rare_tripped || rare.status().checks != 0u;
    b.baro_refusals = k >= 1000 ? (k - 1000) / 20 : 0;  // from 10 s: 5 a second
    often.Update(b);
    if (often_tripped_s < 0 && (often.status().checks & msgs::kCheckBaroInconsistent)) often_tripped_s = 0.01 * k;
  }
  CHECK_FALSE(rare_tripped);
  // 5/s into a 10 s window from the first refusal at 10.2 s: the mean rate passes 1/s
  // 10 ln(5/4) = 2.23 s later; each refusal's step lifts it over at the one of 12.4 s.
  CHECK(often_tripped_s == Approx(12.4).margin(0.05));
}

TEST_CASE("Nav health: the field's strength against its strength at rest", "[integrity]") {
  nav::NavHealthParams p;  // 25 % either way
  nav::NavHealthMonitor m(p);
  msgs::MagSample mag;
  mag.field_B = Eigen::Vector3d(2e-5, 0.0, -4.5e-5);  // |B| = 49.2 uT
  msgs::TimeNs t = 0;
  for (int k = 0; k < 60; ++k, t += kStepNs) {  // on the ground: the reference forms
    mag.t_sample = t;
    mag.field_B.y() = 1e-9 * k;
    m.OnMag(mag);
    m.Update(Aided(t, false));
  }
  auto fly_with = [&](double scale) {
    mag.t_sample = t;
    mag.field_B = scale * Eigen::Vector3d(2e-5, 1e-9 * (t % 7), -4.5e-5);
    m.OnMag(mag);
    m.Update(Aided(t));
    t += kStepNs;
    return m.status().checks;
  };
  CHECK(fly_with(1.2) == 0u);
  CHECK(fly_with(0.8) == 0u);
  CHECK(fly_with(1.3) == msgs::kCheckMagImplausible);
  CHECK(fly_with(0.7) == msgs::kCheckMagImplausible);
}

TEST_CASE("Nav health: a frozen camera and a blind one", "[integrity]") {
  nav::NavHealthParams p;  // 3 repeats in a row; 20 looked-at frames under 10 features
  nav::NavHealthMonitor m(p);
  msgs::TimeNs t = 0;
  auto frame = [&](bool repeated, bool processed, int features) {
    m.OnFrame(Frame(t, repeated, processed, features), kHigh);
    m.Update(Aided(t));
    t += kStepNs;
    return m.status().checks;
  };
  frame(false, true, 300);
  CHECK(frame(true, false, 0) == 0u);
  CHECK(frame(true, false, 0) == 0u);
  CHECK(frame(true, false, 0) == msgs::kCheckCameraFrozen);
  CHECK(frame(false, true, 300) == 0u);
  for (int k = 0; k < 19; ++k) REQUIRE(frame(false, true, 5) == 0u);
  CHECK(frame(false, false, 0) == 0u);  // a frame the front end skipped says nothing
  CHECK(frame(false, true, 5) == msgs::kCheckCameraBlind);
  CHECK(frame(false, true, 50) == 0u);
  // On the ground none of it counts.
  m.Update(Aided(t, false));
  for (int k = 0; k < 5; ++k) m.OnFrame(Frame(t, true, false, 0), kHigh);
  m.Update(Aided(t, false));
  CHECK((m.status().checks & msgs::kCheckCameraFrozen) == 0u);
}

TEST_CASE("Nav health: blindness is judged only where the ground has texture to see", "[integrity]") {
  nav::NavHealthParams p;  // 20 frames under 10 features, at 30 m or more
  nav::NavHealthMonitor m(p);
  msgs::TimeNs t = 0;
  auto frames = [&](double height_m, int n) {
    for (int k = 0; k < n; ++k, t += kStepNs) {
      m.OnFrame(Frame(t, false, true, 3), height_m);
      m.Update(Aided(t));
    }
    return m.status().checks & msgs::kCheckCameraBlind;
  };
  CHECK(frames(20.0, 100) == 0u);  // a landing's last metres: no features, no verdict
  CHECK(frames(32.0, 19) == 0u);
  CHECK(frames(32.0, 1) == msgs::kCheckCameraBlind);
}

TEST_CASE("Nav health: a camera suddenly far darker than the ground it has been seeing", "[integrity]") {
  nav::NavHealthParams p;  // 10 frames under 0.4 of the reference (30 s); absolute bound 20
  msgs::TimeNs t = 0;
  nav::NavHealthMonitor m(p);
  auto frames = [&](double mean, int n) {
    for (int k = 0; k < n; ++k, t += 100'000'000) {
      m.OnFrame(Frame(t, false, true, 300, mean), kHigh);
      m.Update(Aided(t));
    }
    return m.status().checks & msgs::kCheckCameraExposure;
  };
  CHECK(frames(160.0, 300) == 0u);  // 30 s over bright ground
  CHECK(frames(35.0, 9) == 0u);     // a gain of 0.2: above the absolute bound
  CHECK(frames(35.0, 1) == msgs::kCheckCameraExposure);
  CHECK(frames(35.0, 600) == msgs::kCheckCameraExposure);  // the reference waits for good frames
  CHECK(frames(160.0, 1) == 0u);
  // Ground that darkens over a minute (a field, then a forest) is no fault: the reference follows.
  double mean = 160.0;
  for (int k = 0; k < 600; ++k) {
    mean -= 0.2;  // to 40 grey levels in 60 s
    REQUIRE(frames(mean, 1) == 0u);
  }
}

TEST_CASE("Nav health: the map's scale says the height is wrong", "[integrity]") {
  nav::NavHealthParams p;  // the mean of 10 scales off 1 by 0.03
  nav::NavHealthMonitor m(p);
  msgs::TimeNs t = 0;
  auto fix = [&](double scale, double height_m) {
    msgs::VisionFrameReport f = Frame(t, false, true, 300);
    f.fix_scale = scale;
    m.OnFrame(f, height_m);
    m.Update(Aided(t));
    t += kStepNs;
    return m.status().checks & msgs::kCheckHeightScale;
  };
  Rng rng(5);
  for (int k = 0; k < 200; ++k) REQUIRE(fix(1.0 + 0.002 * rng.Normal(), kHigh) == 0u);  // healthy scatter
  for (int k = 0; k < 50; ++k) REQUIRE(fix(1.2, 5.0) == 0u);                            // too low to judge
  CHECK(fix(0.0, kHigh) == 0u);                                                         // a frame without an alignment
  for (int k = 0; k < 3; ++k) REQUIRE(fix(1.08, kHigh) == 0u);                          // the window's mean 1.024
  CHECK(fix(1.08, kHigh) == msgs::kCheckHeightScale);                                   // ... 1.032
  for (int k = 0; k < 10; ++k) fix(1.0, kHigh);
  CHECK(fix(1.0, kHigh) == 0u);
  for (int k = 0; k < 10; ++k) fix(0.96, kHigh);  // too low a height reads as a scale under 1
  CHECK(fix(0.96, kHigh) == msgs::kCheckHeightScale);
  // Until the window is full there is no verdict.
  nav::NavHealthMonitor fresh(p);
  fresh.Update(Aided(t));  // in flight
  for (int k = 0; k < 9; ++k, t += kStepNs) {
    msgs::VisionFrameReport f = Frame(t, false, true, 300);
    f.fix_scale = 1.2;
    fresh.OnFrame(f, kHigh);
    fresh.Update(Aided(t));
  }
  CHECK((fresh.status().checks & msgs::kCheckHeightScale) == 0u);
  msgs::VisionFrameReport f = Frame(t, false, true, 300);
  f.fix_scale = 1.2;
  fresh.OnFrame(f, kHigh);
  fresh.Update(Aided(t));
  CHECK(fresh.status().checks == msgs::kCheckHeightScale);
  CHECK(fresh.status().reason == "height disagrees with the camera (map scale 1.200)");
}

TEST_CASE("Nav health: the motor monitor's verdict degrades it", "[integrity]") {
  nav::NavHealthMonitor m({});
  nav::NavHealthInputs in = Aided(0);
  in.motor_failing = true;
  m.Update(in);
  CHECK(m.status().state == NavHealthState::kDegraded);
  CHECK(m.status().reason == "motor failing");
}

TEST_CASE("Nav health: the odometry and the magnetometer refused again and again", "[integrity]") {
  nav::NavHealthMonitor m({});
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    nav::NavHealthInputs in = Aided(static_cast<msgs::TimeNs>(k) * kStepNs);
    in.odometry_refusals = k / 200;  // one every 2 s: within the bound
    in.mag_refusals = k / 200;
    m.Update(in);
    REQUIRE(m.status().checks == 0u);
  }
  nav::NavHealthMonitor odo({}), mag({});
  for (int k = 0; k <= 1000; ++k) {
    nav::NavHealthInputs a = Aided(static_cast<msgs::TimeNs>(k) * kStepNs), b = a;
    a.odometry_refusals = k / 10;  // every odometry fix at 10 Hz
    b.mag_refusals = k / 5;        // 20 a second
    odo.Update(a);
    mag.Update(b);
  }
  CHECK(odo.status().checks == msgs::kCheckOdometryInconsistent);
  CHECK(odo.status().reason == "odometry inconsistent");
  CHECK(mag.status().checks == msgs::kCheckMagInconsistent);
}

TEST_CASE("Nav health: a silent camera, and one too dark or too bright", "[integrity]") {
  nav::NavHealthParams p;  // silent after 1 s; 10 frames under 20 or over 235 grey levels
  nav::NavHealthMonitor m(p);
  msgs::TimeNs t = 0;
  for (int k = 0; k < 50; ++k, t += 100'000'000) {  // 10 Hz, 5 s
    m.OnFrame(Frame(t, false, true, 300), kHigh);
    m.Update(Aided(t));
    REQUIRE(m.status().checks == 0u);
  }
  // The frames stop: 0.9 s later nothing, 1.1 s later silent.
  m.Update(Aided(t + 800'000'000));
  CHECK(m.status().checks == 0u);
  m.Update(Aided(t + 1'000'000'000));
  CHECK(m.status().checks == msgs::kCheckCameraSilent);
  t += 1'000'000'000;
  auto frames = [&](double mean, int n) {
    for (int k = 0; k < n; ++k, t += 100'000'000) {
      m.OnFrame(Frame(t, false, true, 300, mean), kHigh);
      m.Update(Aided(t));
    }
    return m.status().checks;
  };
  CHECK(frames(100.0, 1) == 0u);  // back: not silent
  CHECK(frames(10.0, 9) == 0u);   // nine dark frames: not yet
  CHECK(frames(10.0, 1) == msgs::kCheckCameraExposure);
  CHECK(frames(120.0, 1) == 0u);
  CHECK(frames(250.0, 10) == msgs::kCheckCameraExposure);  // blinded
  CHECK(frames(120.0, 1) == 0u);
  CHECK(frames(45.0, 10) == 0u);  // dim, but within the flight's range
}

TEST_CASE("Nav health: an IMU that misses samples again and again, and one that misses none", "[integrity]") {
  nav::NavHealthParams p;  // 20 missing a second, over 1 s
  auto fly = [&](int keep_one_in, int drop_every) {
    nav::NavHealthMonitor m(p);
    msgs::ImuSample imu;
    imu.specific_force_B = Eigen::Vector3d(0.0, 0.0, 9.81);
    for (int k = 0; k < 3000; ++k) {  // 3 s at 1 kHz
      imu.t_sample = static_cast<msgs::TimeNs>(k) * 1'000'000;
      imu.w_WB_B.x() = 1e-4 * k;  // alive
      const bool dropped = drop_every > 0 && k % drop_every == 0;
      if (k % keep_one_in == 0 && !dropped) m.OnImu(imu);
      if (k % 10 == 0) m.Update(Aided(imu.t_sample));
    }
    return m.status().checks & msgs::kCheckImuIntermittent;
  };
  CHECK(fly(1, 0) == 0u);                            // every sample
  CHECK(fly(1, 100) == 0u);                          // 10 missing a second: within the bound
  CHECK(fly(1, 20) == msgs::kCheckImuIntermittent);  // 50 a second
  CHECK(fly(1, 3) == msgs::kCheckImuIntermittent);   // a third of them
  CHECK(fly(2, 0) == 0u);                            // a 500 Hz IMU that sends all it has is no intermittent one
}

TEST_CASE("Nav health: a gyro far noisier than a working one, a working one with motion is not", "[integrity]") {
  nav::NavHealthParams p;  // 0.02 rad/s a sample
  auto fly = [&](double gyro_sigma, double accel_sigma) {
    nav::NavHealthMonitor m(p);
    Rng rng(3);
    msgs::ImuSample imu;
    for (int k = 0; k < 3000; ++k) {  // 3 s at 1 kHz, turning briskly
      const double s = 1e-3 * k;
      imu.t_sample = static_cast<msgs::TimeNs>(k) * 1'000'000;
      imu.w_WB_B = Eigen::Vector3d(0.8 * std::sin(3.0 * s), 0.5 * std::cos(2.0 * s), 0.3 * s);
      imu.specific_force_B = Eigen::Vector3d(2.0 * std::sin(s), 1.0, 9.81 + std::cos(4.0 * s));
      for (int i = 0; i < 3; ++i) {
        imu.w_WB_B[i] += gyro_sigma * rng.Normal();
        imu.specific_force_B[i] += accel_sigma * rng.Normal();
      }
      m.OnImu(imu);
      if (k % 10 == 0) m.Update(Aided(imu.t_sample));
    }
    return m.status().checks & (msgs::kCheckGyroNoisy | msgs::kCheckAccelNoisy);
  };
  CHECK(fly(0.003, 0.09) == 0u);  // the datasheet's noise, per sample
  CHECK(fly(0.1, 0.09) == msgs::kCheckGyroNoisy);
  CHECK(fly(0.003, 2.0) == msgs::kCheckAccelNoisy);
}

TEST_CASE("Nav health: one magnetometer axis stuck is a stuck magnetometer", "[integrity]") {
  nav::NavHealthMonitor m({});
  msgs::MagSample mag;
  msgs::TimeNs t = 0;
  for (int k = 0; k < 60; ++k, t += kStepNs) {
    mag.t_sample = t;
    mag.field_B = Eigen::Vector3d(2e-5 + 1e-9 * k, 3e-7 * (k % 9), -4.5e-5 + 1e-9 * (k % 4));
    mag.field_B.y() = 1e-6;  // y frozen, x and z alive
    m.OnMag(mag);
    m.Update(Aided(t));
  }
  CHECK(m.status().checks == msgs::kCheckMagStuck);
}

#include "rig/faults/fault_injector.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "rig/faults/fault_severity.h"

using namespace boomerang;
using rig::FaultComponent;
using rig::FaultInjector;
using rig::FaultParams;
using rig::FaultType;

namespace {
constexpr msgs::TimeNs kMs = 1'000'000;

FaultParams Fault(FaultComponent c, FaultType t, double start_s = 1.0, double severity = 1.0) {
  FaultParams f;
  f.component = c;
  f.type = t;
  f.start_s = start_s;
  f.severity = severity;
  return f;
}

msgs::ImuSample Imu(msgs::TimeNs t) {
  msgs::ImuSample m;
  m.t_sample = t;
  const double s = msgs::ToSeconds(t);
  m.specific_force_B = Eigen::Vector3d(0.1 * s, 0.2 * s, 9.81);
  m.w_WB_B = Eigen::Vector3d(0.01 * s, -0.02 * s, 0.03 * s);
  return m;
}
}  // namespace

TEST_CASE("Faults: severity scales each type's full-scale figure, a type's own key overrides it", "[faults]") {
  FaultParams f = Fault(FaultComponent::kGyro, FaultType::kBias, 0.0, 0.5);
  CHECK(rig::FaultSize(f) == Approx(0.5 * rig::FullScale(FaultComponent::kGyro, FaultType::kBias)));
  CHECK(rig::FullScale(FaultComponent::kGyro, FaultType::kBias) == Approx(0.2));
  f.bias = 0.03;
  CHECK(rig::FaultSize(f) == 0.03);
  CHECK(rig::FaultSize(Fault(FaultComponent::kCamera, FaultType::kDark, 0.0, 0.25)) == Approx(0.75));
  CHECK(rig::FaultSize(Fault(FaultComponent::kCamera, FaultType::kOverexposed, 0.0, 0.5)) == Approx(4.5));
  CHECK(rig::FaultSize(Fault(FaultComponent::kMotor, FaultType::kThrustLoss, 0.0, 0.3)) == Approx(0.3));
  CHECK(rig::FaultSize(Fault(FaultComponent::kBaro, FaultType::kIntermittent, 0.0, 0.4)) == Approx(0.4));
  // Severity 0 is harmless for every sized type.
  for (FaultType t : {FaultType::kNoise, FaultType::kBias, FaultType::kDrift, FaultType::kScale, FaultType::kDelay}) {
    CHECK(rig::FaultSize(Fault(FaultComponent::kAccel, t, 0.0, 0.0)) == 0.0);
  }
}

TEST_CASE("Faults: the component table", "[faults]") {
  CHECK(rig::FaultTypeApplies(FaultComponent::kGyro, FaultType::kStuck));
  CHECK(rig::FaultTypeApplies(FaultComponent::kCamera, FaultType::kFog));
  CHECK(rig::FaultTypeApplies(FaultComponent::kMotor, FaultType::kThrustLoss));
  CHECK_FALSE(rig::FaultTypeApplies(FaultComponent::kGyro, FaultType::kFog));
  CHECK_FALSE(rig::FaultTypeApplies(FaultComponent::kGps, FaultType::kScale));
  CHECK_FALSE(rig::FaultTypeApplies(FaultComponent::kRc, FaultType::kStuck));
  CHECK(rig::DefaultFaultName(FaultComponent::kMotor, FaultType::kThrustLoss, 2) == "motor2.thrust_loss");
}

TEST_CASE("Faults: none change nothing", "[faults]") {
  FaultInjector none({}, 1, {});
  CHECK(none.empty());
  for (msgs::TimeNs t = 0; t < 100 * kMs; t += kMs) {
    none.Update(t);
    msgs::ImuSample m = Imu(t);
    REQUIRE(none.Imu(&m));
    REQUIRE(m.w_WB_B == Imu(t).w_WB_B);
  }
  CHECK(none.MotorFactor(0) == 1.0);
  CHECK(none.CameraTakes(0));
}

TEST_CASE("Faults: a gyro bias on one axis acts from its start to its end, named in the events", "[faults]") {
  FaultParams f = Fault(FaultComponent::kGyro, FaultType::kBias, 1.0, 0.5);
  f.axis = rig::FaultAxis::kY;
  f.duration_s = 2.0;
  FaultInjector inj({f}, 7, {});
  auto at = [&](double s) {
    const msgs::TimeNs t = static_cast<msgs::TimeNs>(s * 1e9);
    inj.Update(t);
    msgs::ImuSample m = Imu(t);
    REQUIRE(inj.Imu(&m));
    return (m.w_WB_B - Imu(t).w_WB_B).eval();
  };
  CHECK(at(0.5).norm() == 0.0);
  CHECK(at(1.5).isApprox(Eigen::Vector3d(0.0, 0.1, 0.0)));
  CHECK(at(3.5).norm() == 0.0);
  REQUIRE(inj.events().size() == 2);
  CHECK(inj.events()[0].fault == "gyro.bias");
  CHECK(inj.events()[0].what == "start");
  CHECK(inj.events()[0].t == 1'500'000'000);  // the first tick at or after start_s
  CHECK(inj.events()[1].what == "end");
  CHECK(inj.records()[0].end_s == Approx(3.5));
}

TEST_CASE("Faults: stuck holds the first reading, drift grows, scale multiplies", "[faults]") {
  FaultInjector stuck({Fault(FaultComponent::kAccel, FaultType::kStuck, 0.0)}, 1, {});
  stuck.Update(0);
  msgs::ImuSample first = Imu(10 * kMs);
  REQUIRE(stuck.Imu(&first));
  msgs::ImuSample later = Imu(500 * kMs);
  REQUIRE(stuck.Imu(&later));
  CHECK(later.specific_force_B == first.specific_force_B);
  CHECK(later.w_WB_B == Imu(500 * kMs).w_WB_B);  // the gyro on the same chip is not

  FaultParams drift = Fault(FaultComponent::kBaro, FaultType::kDrift, 1.0);
  drift.drift_rate = 3.0;  // Pa/s
  FaultInjector d({drift}, 1, {});
  d.Update(1'000'000'000);
  msgs::BaroSample b;
  b.t_sample = 11'000'000'000;
  b.pressure_pa = 100000;
  REQUIRE(d.Baro(&b));
  CHECK(b.pressure_pa == 100030);

  FaultParams scale = Fault(FaultComponent::kMag, FaultType::kScale, 0.0);
  scale.scale_error = 0.5;
  FaultInjector sc({scale}, 1, {});
  sc.Update(0);
  msgs::MagSample mag;
  mag.field_B = Eigen::Vector3d(2e-5, 0.0, -4e-5);
  REQUIRE(sc.Mag(&mag));
  CHECK(mag.field_B.isApprox(Eigen::Vector3d(3e-5, 0.0, -6e-5)));
}

TEST_CASE("Faults: a delay hands on the sample of delay_s ago, after a silence as long", "[faults]") {
  FaultParams f = Fault(FaultComponent::kGyro, FaultType::kDelay, 0.0);
  f.delay_s = 0.02;  // 20 samples at 1 kHz
  FaultInjector inj({f}, 1, {});
  inj.Update(0);
  int silent = 0;
  for (int i = 0; i < 100; ++i) {
    const msgs::TimeNs t = static_cast<msgs::TimeNs>(i) * kMs;
    msgs::ImuSample m = Imu(t);
    if (!inj.Imu(&m)) {
      ++silent;
      continue;
    }
    REQUIRE(m.t_sample == t);                                // stamped as it arrives
    REQUIRE(m.w_WB_B == Imu(t - 20 * kMs).w_WB_B);           // the gyro of 20 ms ago
    REQUIRE(m.specific_force_B == Imu(t).specific_force_B);  // the accelerometer now
  }
  CHECK(silent == 20);
}

TEST_CASE("Faults: intermittent drops about its probability, from its own stream", "[faults]") {
  auto dropped = [](double p, std::uint64_t seed) {
    FaultParams f = Fault(FaultComponent::kMag, FaultType::kIntermittent, 0.0);
    f.dropout_probability = p;
    FaultInjector inj({f}, seed, {});
    inj.Update(0);
    int n = 0;
    for (int i = 0; i < 10000; ++i) {
      msgs::MagSample m;
      n += inj.Mag(&m) ? 0 : 1;
    }
    return n;
  };
  CHECK(dropped(0.0, 1) == 0);
  CHECK(dropped(1.0, 1) == 10000);
  CHECK(dropped(0.3, 1) == Approx(3000).margin(150));
  CHECK(dropped(0.3, 1) == dropped(0.3, 1));  // deterministic
  CHECK(dropped(0.3, 1) != dropped(0.3, 2));
}

TEST_CASE("Faults: off silences a sensor, the RC's says the link is gone", "[faults]") {
  FaultInjector inj(
      {Fault(FaultComponent::kBaro, FaultType::kOff, 0.0), Fault(FaultComponent::kRc, FaultType::kOff, 0.0),
       Fault(FaultComponent::kCamera, FaultType::kOff, 0.0)},
      1, {});
  inj.Update(0);
  msgs::BaroSample b;
  CHECK_FALSE(inj.Baro(&b));
  msgs::RcFrame rc;
  rc.link_ok = true;
  CHECK(inj.Rc(&rc));
  CHECK_FALSE(rc.link_ok);
  CHECK_FALSE(inj.CameraTakes(0));
}

TEST_CASE("Faults: the camera's dark, overexposed, fogged, noisy, frozen and delayed frames", "[faults]") {
  msgs::Image in;
  in.pixels = cv::Mat(48, 64, CV_8UC1);
  for (int r = 0; r < in.pixels.rows; ++r) {
    for (int c = 0; c < in.pixels.cols; ++c)
      in.pixels.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(((r / 4 + c / 4) % 2) * 200 + 20);
  }
  auto through = [&](FaultParams f, const msgs::Image& frame) {
    FaultInjector inj({f}, 1, {});
    inj.Update(0);
    msgs::Image out;
    REQUIRE(inj.Image(frame, &out));
    return out.pixels.clone();
  };
  FaultParams dark = Fault(FaultComponent::kCamera, FaultType::kDark, 0.0, 0.5);
  CHECK(through(dark, in).at<std::uint8_t>(0, 0) == 10);
  FaultParams over = Fault(FaultComponent::kCamera, FaultType::kOverexposed, 0.0, 1.0);
  CHECK(through(over, in).at<std::uint8_t>(0, 0) == 160);
  CHECK(through(over, in).at<std::uint8_t>(0, 4) == 255);  // clipped white
  FaultParams fog = Fault(FaultComponent::kCamera, FaultType::kFog, 0.0, 0.5);
  const cv::Mat fogged = through(fog, in);
  double lo, hi;
  cv::minMaxLoc(fogged(cv::Rect(8, 8, 40, 30)), &lo, &hi);
  CHECK(hi - lo < 120);  // the checkerboard's 200 of contrast washed out
  FaultParams noise = Fault(FaultComponent::kCamera, FaultType::kNoise, 0.0, 0.5);
  CHECK(cv::norm(through(noise, in), in.pixels, cv::NORM_L1) > 0.0);

  FaultInjector frozen({Fault(FaultComponent::kCamera, FaultType::kFrozen, 0.0)}, 1, {});
  frozen.Update(0);
  msgs::Image out, other = in;
  REQUIRE(frozen.Image(in, &out));
  const cv::Mat first = out.pixels.clone();
  other.pixels = cv::Mat(255 - in.pixels);  // a buffer of its own
  other.t_sample = 100 * kMs;
  REQUIRE(frozen.Image(other, &out));
  CHECK(cv::norm(out.pixels, first, cv::NORM_L1) == 0.0);
  CHECK(out.t_sample == 100 * kMs);

  FaultParams delay = Fault(FaultComponent::kCamera, FaultType::kDelay, 0.0);
  delay.delay_s = 0.2;  // 2 frames at 10 Hz
  FaultInjector delayed({delay}, 1, {});
  delayed.Update(0);
  CHECK_FALSE(delayed.Image(in, &out));
  CHECK_FALSE(delayed.Image(other, &out));
  msgs::Image third = in;
  third.pixels = cv::Mat(in.pixels / 2);
  REQUIRE(delayed.Image(third, &out));
  CHECK(cv::norm(out.pixels, in.pixels, cv::NORM_L1) == 0.0);
}

TEST_CASE("Faults: a motor's thrust factor", "[faults]") {
  FaultParams loss = Fault(FaultComponent::kMotor, FaultType::kThrustLoss, 0.0, 0.3);
  loss.motor = 2;
  FaultParams off = Fault(FaultComponent::kMotor, FaultType::kOff, 5.0);
  off.motor = 1;
  FaultInjector inj({loss, off}, 1, {});
  inj.Update(0);
  CHECK(inj.MotorFactor(2) == Approx(0.7));
  CHECK(inj.MotorFactor(1) == 1.0);
  inj.Update(5'000'000'000);
  CHECK(inj.MotorFactor(1) == 0.0);
  CHECK(inj.MotorFactor(0) == 1.0);
}

TEST_CASE("Faults: detected by a check that was not failing when it took effect, or by a failsafe", "[faults]") {
  // A barometer drifting 2 Pa/s acts once it is a metre (12 Pa) off.
  FaultInjector inj({Fault(FaultComponent::kBaro, FaultType::kDrift, 1.0),
                     Fault(FaultComponent::kMotor, FaultType::kThrustLoss, 1.0, 0.5)},
                    1, {});
  inj.ObserveNav(500 * kMs, msgs::kCheckUnfixed, nullptr);  // before the start: nothing
  inj.Update(1'000'000'000);
  msgs::BaroSample baro;
  baro.t_sample = 1'000'000'000;
  baro.pressure_pa = 101325;
  inj.Baro(&baro);
  CHECK(inj.records()[0].effective_at_s < 0);
  CHECK(inj.records()[1].effective_at_s == Approx(1.0));        // a motor acts at once
  inj.ObserveNav(1'000'000'000, msgs::kCheckUnfixed, nullptr);  // already failing: not a sign
  inj.ObserveNav(1'200'000'000, msgs::kCheckUnfixed | msgs::kCheckGyroBias, nullptr);
  CHECK(inj.records()[0].detected_at_s < 0);             // latent: no sign can be its
  CHECK(inj.records()[1].detected_at_s == Approx(1.2));  // the motor's: any fresh sign
  baro.t_sample = 7'000'000'000;
  inj.Baro(&baro);  // 12 Pa off: not yet more
  CHECK(inj.records()[0].effective_at_s < 0);
  baro.t_sample = 8'000'000'000;
  baro.pressure_pa = 101325;
  inj.Baro(&baro);
  CHECK(baro.pressure_pa == 101339u);
  CHECK(inj.records()[0].effective_at_s == Approx(8.0));
  inj.ObserveNav(8'000'000'000, msgs::kCheckUnfixed | msgs::kCheckGyroBias, nullptr);  // failing then: not a sign
  CHECK(inj.records()[0].detected_at_s < 0);
  inj.ObserveNav(9'000'000'000, msgs::kCheckUnfixed | msgs::kCheckGyroBias | msgs::kCheckBaroInconsistent, nullptr);
  CHECK(inj.records()[0].detected_at_s == Approx(9.0));
  CHECK(inj.records()[0].detected_by == "nav health: barometer inconsistent");
  // A stuck reading acts at once: samples that repeat bit for bit are no working sensor's.
  FaultInjector stuck({Fault(FaultComponent::kBaro, FaultType::kStuck, 1.0)}, 1, {});
  stuck.Update(1'000'000'000);
  baro.t_sample = 1'020'000'000;
  stuck.Baro(&baro);
  CHECK(stuck.records()[0].effective_at_s == Approx(1.02));
  FaultInjector motor({Fault(FaultComponent::kMotor, FaultType::kThrustLoss, 0.0, 0.5)}, 1, {});
  motor.Update(0);
  motor.ObserveNav(0, 0, nullptr);
  motor.ObserveNav(3'000'000'000, 0, "motor");
  CHECK(motor.records()[0].detected_by == "failsafe: motor");
}

TEST_CASE("Faults: a fault takes effect when it first changes what the nav gets", "[faults]") {
  // A gyro's scale error is latent while nothing turns (noise-sized rates are no turn).
  FaultInjector gyro({Fault(FaultComponent::kGyro, FaultType::kScale, 1.0, 0.2)}, 1, {});  // 10 %
  gyro.Update(1'000'000'000);
  msgs::ImuSample imu;
  imu.t_sample = 1'000'000'000;
  imu.w_WB_B = Eigen::Vector3d(0.003, -0.002, 0.05);  // 0.005 rad/s of error: under 0.01
  gyro.Imu(&imu);
  CHECK(gyro.records()[0].effective_at_s < 0);
  imu.t_sample = 2'000'000'000;
  imu.w_WB_B.z() = 0.5;  // the turn: 0.05 rad/s of error
  gyro.Imu(&imu);
  CHECK(gyro.records()[0].effective_at_s == Approx(2.0));
  // A GPS withheld while it has no fix (jammed) changes nothing; with a fix it does.
  FaultInjector gps({Fault(FaultComponent::kGps, FaultType::kOff, 1.0)}, 1, {});
  gps.Update(1'000'000'000);
  msgs::GpsFix fix;
  fix.t_sample = 1'000'000'000;
  fix.has_fix = false;
  CHECK_FALSE(gps.Gps(&fix));
  CHECK(gps.records()[0].effective_at_s < 0);
  fix.t_sample = 3'000'000'000;
  fix.has_fix = true;
  CHECK_FALSE(gps.Gps(&fix));
  CHECK(gps.records()[0].effective_at_s == Approx(3.0));
  // The camera: a frame not taken, or altered, at once.
  FaultInjector camera({Fault(FaultComponent::kCamera, FaultType::kOff, 1.0)}, 1, {});
  camera.Update(1'000'000'000);
  CHECK_FALSE(camera.CameraTakes(1'100'000'000));
  CHECK(camera.records()[0].effective_at_s == Approx(1.1));
}

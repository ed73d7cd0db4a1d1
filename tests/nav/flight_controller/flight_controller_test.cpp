#include "nav/flight_controller/flight_controller.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "nav/control/attitude.h"
#include "nav/control/gain_profile.h"
#include "nav/estimation/isa.h"
#include "tests/nav/control/quad_model.h"

using namespace boomerang;
using namespace boomerang::nav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.80665;
constexpr double kDeclination = 14.37 * kDeg;
constexpr double kInclination = 65.94 * kDeg;
constexpr double kFieldAltitudeM = 130.0;
using State = CommandFailsafeState;

FlightControllerParams Params() {
  FlightControllerParams p;
  p.stabiliser = TunedGains().stabiliser;  // as the rig copies the gain profile's in
  p.ahrs.mag_declination_rad = kDeclination;
  return p;
}

// The test quadrotor (tests/nav/control/quad_model.h) on flat ground, and perfect
// sensors on it at their rates: IMU 1 kHz, magnetometer 100 Hz, barometer 50 Hz (whole Pa).
// The FC's stabiliser runs at 250 Hz; the companion's commands at 100 Hz while the link is up.
struct Bench {
  explicit Bench(double yaw) {
    model.q_ = FromEulerZyx({0, 0, yaw});
    const double F = 50.82e-6;
    field_W = F * Eigen::Vector3d(std::cos(kInclination) * std::sin(kDeclination),
                                  std::cos(kInclination) * std::cos(kDeclination), -std::sin(kInclination));
  }

  // One millisecond. cmd: what the companion sends (null: nothing arrives).
  void Tick(const msgs::AttitudeHeightCommand* cmd) {
    const msgs::TimeNs t = k * 1'000'000LL;
    msgs::ImuSample imu;
    imu.t_sample = t;
    imu.specific_force_B = model.q_.conjugate() * (a_W + Eigen::Vector3d(0, 0, kG));
    imu.w_WB_B = model.w_;
    fc.OnImu(imu);
    if (k % 10 == 0) {
      msgs::MagSample m;
      m.t_sample = t;
      m.field_B = model.q_.conjugate() * field_W;
      fc.OnMag(m);
      if (cmd != nullptr) {
        msgs::AttitudeHeightCommand c = *cmd;
        c.t_sample = t;
        fc.OnControl(c);
      }
    }
    if (k % 20 == 0) {
      msgs::BaroSample b;
      b.t_sample = t;
      b.pressure_pa =
          static_cast<std::uint32_t>(std::lround(nav::isa::PressureFromAltitude(kFieldAltitudeM + model.p_W_.z())));
      fc.OnBaro(b);
    }
    if (k % 4 == 0) motors = fc.RunStabiliser(t);
    const Eigen::Vector3d v_before = model.v_;
    model.Step(motors, 1e-3);
    if (model.p_W_.z() <= 0.0) {  // the ground holds it up
      model.p_W_.z() = 0.0;
      model.v_.z() = std::max(0.0, model.v_.z());
    }
    a_W = (model.v_ - v_before) / 1e-3;
    ++k;
  }
  void Run(double seconds, const msgs::AttitudeHeightCommand* cmd) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds * 1000.0)); ++i) Tick(cmd);
  }
  msgs::TimeNs now() const { return k * 1'000'000LL; }
  void Arm(msgs::NavState s = msgs::NavState::kTakeoff) {
    msgs::NavStatus st;
    st.t_sample = now();
    st.state = s;
    fc.OnNavStatus(st);
  }

  FlightController fc{Params()};
  test::QuadModel model;
  Eigen::Vector3d field_W;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  msgs::MotorCommand motors;
  std::int64_t k = 0;
};

double MaxPower(const msgs::MotorCommand& m) { return *std::max_element(m.power.begin(), m.power.end()); }

}  // namespace

TEST_CASE(
    "FlightController: disarmed zero power, armed it flies the command on its own estimate, the link lost, it "
    "holds, descends and lands",
    "[fc][flight_controller]") {
  const double yaw = 30 * kDeg;
  Bench b(yaw);
  msgs::RcFrame rc;
  rc.link_ok = true;
  rc.return_home_switch = true;
  b.fc.OnRc(rc);

  // On the ground, disarmed: it levels, but the motors stay off.
  b.Run(1.0, nullptr);
  CHECK(b.fc.ahrs().initialized());
  CHECK(b.fc.height_filter().initialized());
  CHECK(MaxPower(b.motors) == 0.0);
  CHECK(b.model.p_W_.z() == 0.0);
  msgs::VehicleStatus st = b.fc.Status(b.now());
  CHECK(st.state == msgs::VehicleState::kDisarmed);
  CHECK(st.rc_link_ok);
  CHECK(st.return_home_switch);
  CHECK_FALSE(st.command_failsafe);
  CHECK(st.thrust_ratio == 0.0);
  // Absolute ENU yaw from the magnetometer, the declination removed.
  const msgs::Vector3Stamped rot = b.fc.Rotation(b.now());
  CHECK(rot.t_sample == b.now());
  CHECK(rot.value.z() == Approx(yaw).margin(1e-6));
  CHECK(std::abs(rot.value.x()) < 1e-6);

  // Armed on the mission's status; the companion asks for 2 m.
  b.Arm();
  msgs::AttitudeHeightCommand cmd;
  cmd.yaw = yaw;
  cmd.height_m = 2.0;
  b.Run(8.0, &cmd);
  CHECK(b.fc.failsafe_state() == State::kNominal);
  CHECK(b.model.p_W_.z() == Approx(2.0).margin(0.2));
  CHECK(b.fc.estimate().p_WB.z() == Approx(b.model.p_W_.z()).margin(0.1));
  CHECK(b.fc.estimate().q_WB.angularDistance(b.model.q_) < 0.5 * kDeg);
  for (double p : b.motors.power) {
    CHECK(p > 0.5);  // about the hover power
    CHECK(p < 0.9);
  }
  st = b.fc.Status(b.now());
  CHECK(st.state == msgs::VehicleState::kAirborne);
  CHECK_FALSE(st.command_failsafe);
  CHECK(st.thrust_ratio == Approx(1.0).margin(0.1));
  CHECK(b.fc.flown_command().height_m == 2.0);

  // The link goes: level, hold the height it has.
  const msgs::TimeNs lost = b.now();
  b.Run(0.49, nullptr);
  CHECK(b.fc.failsafe_state() == State::kNominal);
  b.Run(0.03, nullptr);
  REQUIRE(b.fc.failsafe_state() == State::kHold);
  CHECK(b.fc.Status(b.now()).command_failsafe);
  CHECK(b.fc.flown_command().roll == 0.0);
  CHECK(b.fc.flown_command().yaw == yaw);
  CHECK(b.fc.flown_command().height_m == Approx(2.0).margin(0.2));
  b.Run(4.9, nullptr);
  CHECK(b.fc.failsafe_state() == State::kHold);
  CHECK(b.model.p_W_.z() == Approx(2.0).margin(0.2));
  b.Run(0.2, nullptr);
  CHECK(b.fc.failsafe_state() == State::kDescend);
  // Down at 0.5 m/s, then the touchdown: motors off.
  double max_sink = 0.0;
  double mid_descent_speed = 0.0;
  while (b.fc.failsafe_state() == State::kDescend) {
    b.Tick(nullptr);
    max_sink = std::max(max_sink, -b.model.v_.z());
    if (b.model.p_W_.z() > 1.0) mid_descent_speed = b.model.v_.z();
    REQUIRE(b.now() - lost < msgs::FromSeconds(20.0));
  }
  CHECK(b.fc.failsafe_state() == State::kLanded);
  CHECK(max_sink < 0.6);
  CHECK(mid_descent_speed == Approx(-0.5).margin(0.05));
  // 0.5 s to the timeout, 5 s hold, 4 s down at 0.5 m/s, then the touchdown test (~1.5 s).
  CHECK(msgs::ToSeconds(b.now() - lost) > 10.5);
  CHECK(msgs::ToSeconds(b.now() - lost) < 12.5);
  CHECK(b.model.p_W_.z() == 0.0);
  b.Run(0.1, nullptr);
  CHECK(MaxPower(b.motors) == 0.0);
  st = b.fc.Status(b.now());
  CHECK(st.state == msgs::VehicleState::kLanded);
  CHECK(st.command_failsafe);
  CHECK(st.thrust_ratio == 0.0);
  // Commands coming back do not start it again; the mission's disarm clears it.
  b.Run(1.0, &cmd);
  CHECK(b.fc.failsafe_state() == State::kLanded);
  CHECK(MaxPower(b.motors) == 0.0);
  b.Arm(msgs::NavState::kLanded);
  CHECK_FALSE(b.fc.armed());
  CHECK(b.fc.failsafe_state() == State::kNominal);
}

TEST_CASE("FlightController: a link dead from arming trips the failsafe, which never spins up",
          "[fc][flight_controller]") {
  Bench b(-100 * kDeg);
  b.Run(1.0, nullptr);
  b.Arm();
  const msgs::TimeNs armed = b.now();
  while (b.fc.failsafe_state() == State::kNominal) {
    b.Tick(nullptr);
    CHECK(MaxPower(b.motors) == 0.0);  // armed, but no command to fly yet
    REQUIRE(b.now() - armed < msgs::FromSeconds(2.0));
  }
  CHECK(msgs::ToSeconds(b.now() - armed) == Approx(0.5).margin(0.01));
  CHECK(b.fc.failsafe_state() == State::kLanded);  // idle on the ground: nothing to hold or descend
  CHECK(b.fc.Status(b.now()).command_failsafe);
  b.Run(0.5, nullptr);
  CHECK(MaxPower(b.motors) == 0.0);
  CHECK(b.model.p_W_.z() == 0.0);
}

TEST_CASE("FlightController: invalid or overtaken commands do not feed the timer", "[fc][flight_controller]") {
  Bench b(0.0);
  b.Run(1.0, nullptr);
  b.Arm();
  msgs::AttitudeHeightCommand bad;
  bad.height_m = std::numeric_limits<double>::quiet_NaN();
  b.Run(0.6, &bad);
  CHECK(b.fc.failsafe_state() != State::kNominal);
  CHECK(b.fc.Status(b.now()).command_failsafe);

  Bench c(0.0);
  c.Run(1.0, nullptr);
  c.Arm();
  msgs::AttitudeHeightCommand good;
  good.height_m = 1.0;
  good.t_sample = c.now();
  c.fc.OnControl(good);
  msgs::AttitudeHeightCommand old = good;
  old.t_sample = good.t_sample - 1;
  old.height_m = 5.0;
  c.fc.OnControl(old);  // arrived late, after a newer one
  c.fc.RunStabiliser(c.now());
  CHECK(c.fc.flown_command().height_m == 1.0);
}

TEST_CASE("FlightController: disarming stops the motors and resets", "[fc][flight_controller]") {
  Bench b(0.0);
  b.Run(1.0, nullptr);
  b.Arm();
  msgs::AttitudeHeightCommand cmd;
  cmd.height_m = 1.0;
  b.Run(3.0, &cmd);
  CHECK(MaxPower(b.motors) > 0.3);
  CHECK(b.fc.thrust_ratio() > 0.5);
  b.Arm(msgs::NavState::kIdle);
  b.Run(0.01, &cmd);
  CHECK(MaxPower(b.motors) == 0.0);
  CHECK(b.fc.Status(b.now()).state == msgs::VehicleState::kDisarmed);
  CHECK(b.fc.Status(b.now()).thrust_ratio == 0.0);
}

TEST_CASE("FlightController: the pilot's altitude mode is flown here, position mode and a lost RC are the companion's",
          "[fc][flight_controller][manual]") {
  Bench b(0.0);
  b.Run(1.0, nullptr);
  b.Arm(msgs::NavState::kAltitude);  // the companion's mission: the pilot flies
  msgs::RcFrame rc;
  rc.link_ok = true;
  rc.mode = msgs::ManualMode::kAltitude;
  rc.throttle = 1.0;  // 3 m/s up
  b.fc.OnRc(rc);
  msgs::AttitudeHeightCommand companion;  // what the companion sends meanwhile: stay on the ground
  companion.height_m = 0.0;
  b.Run(4.0, &companion);
  CHECK(b.fc.pilot_flies());
  CHECK(std::isnan(b.fc.flown_command().collective_ratio));
  CHECK(b.model.v_.z() == Approx(3.0).margin(0.2));  // the sticks', not the companion's
  rc.throttle = 0.0;                                 // centred: the height holds
  b.fc.OnRc(rc);
  b.Run(3.0, &companion);
  const double held = b.model.p_W_.z();
  CHECK(held > 8.0);
  b.Run(2.0, &companion);
  CHECK(b.model.p_W_.z() == Approx(held).margin(0.3));
  CHECK_FALSE(b.fc.Status(b.now()).command_failsafe);

  // Position mode needs the companion's estimate: its command flies.
  rc.mode = msgs::ManualMode::kPosition;
  b.fc.OnRc(rc);
  companion.height_m = held + 1.0;
  b.Run(0.1, &companion);
  CHECK_FALSE(b.fc.pilot_flies());
  CHECK(b.fc.flown_command().height_m == companion.height_m);
  // Stabilized: the collective straight from the throttle.
  rc.mode = msgs::ManualMode::kStabilized;
  b.fc.OnRc(rc);
  b.Run(0.1, &companion);
  CHECK(b.fc.pilot_flies());
  CHECK(b.fc.flown_command().collective_ratio == Approx(1.0));
  // The RC link lost: the companion's command until its mission decides.
  rc.link_ok = false;
  b.fc.OnRc(rc);
  b.Run(0.1, &companion);
  CHECK_FALSE(b.fc.pilot_flies());
  CHECK(b.fc.flown_command().height_m == companion.height_m);
  // And once the mission has taken over (a return), the sticks are not flown here.
  rc.link_ok = true;
  rc.mode = msgs::ManualMode::kAltitude;
  b.fc.OnRc(rc);
  b.Arm(msgs::NavState::kReturn);
  b.Run(0.1, &companion);
  CHECK_FALSE(b.fc.pilot_flies());
}

TEST_CASE("The flight controller checks its params", "[fc][flight_controller]") {
  FlightControllerParams p = Params();
  p.failsafe.command_timeout_s = -1.0;
  CHECK_THROWS_AS(FlightController(p), ParamError);
  p = Params();
  p.stabiliser.rate_hz = 0.0;
  CHECK_THROWS_AS(FlightController(p), ParamError);
}

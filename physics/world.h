#pragma once
// The flight dynamics: a Bullet world with a ground plane and the airframe as one rigid
// box, flown motor by motor. Each Step() is one physics tick:
//   1 each motor's rpm follows its power (exact first-order lag)
//   2 the wind at the vehicle: steady + Dryden turbulence
//   3 each motor's thrust is applied at its own arm, reaction torques about z_B, drag on
//     the air-relative velocity; gravity comes from Bullet
//   4 exactly one Bullet step of dt (stepSimulation(dt, 0): no substeps, no interpolation)
//   5 the truth: pose, velocities, acceleration over the step, ground contact, crash.
// Dynamic state: Bullet's body, the motors, the turbulence filter, the last velocity
// (for the acceleration) and the latched crash. There is no SetPose: a reset builds a
// new World (Bullet keeps hidden caches).
// Step() does not allocate: our side holds only fixed-size members, and Bullet draws
// manifolds and collision algorithms from pools made at construction and keeps the
// capacity of its arrays once they have grown to a resting contact (the first steps on
// the ground). tests/physics/world_alloc_test.cpp counts both kinds of allocation over
// rest, take-off, flight, landing and a tip-over.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "physics/airframe.h"
#include "physics/dryden_turbulence.h"
#include "physics/environment.h"
#include "physics/motor.h"
#include "physics/truth.h"
#include "rig/base/msgs/control.h"
#include "rig/base/msgs/time.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

class BulletScene;

enum class CrashCause {
  kNone,
  kHardTouchdown,  // touched the ground descending faster than crash_speed_mps
  kTippedOver,     // tilted past crash_tilt_deg while touching the ground
};

class World {
 public:
  // dt_s: the physics tick, a whole number of nanoseconds (default rig: 0.001 s).
  // turbulence_rng: the stream the Dryden filter draws from; nothing else uses it.
  // p_W0: x, y of the ground point under the drone; z the height of the collision box's
  // bottom above the ground, so 0 places it resting on the plane. yaw0_rad: heading,
  // the angle from east (x) to the body's forward axis, counter-clockwise about up.
  World(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s, Rng turbulence_rng,
        const Eigen::Vector3d& p_W0 = Eigen::Vector3d::Zero(), double yaw0_rad = 0.0);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // Advances one tick with the given motor powers (0..1, clamped; motor order as in
  // airframe.h) and returns the truth after it.
  const Truth& Step(const std::array<double, msgs::kMotorCount>& motor_power);

  // A motor's health (a fault injected by the rig): its thrust and its reaction torque
  // times factor (a damaged propeller, a weak ESC); 1 healthy, 0 stopped.
  void SetMotorFactor(int motor, double factor) { motor_factor_[motor] = factor; }

  // The truth after the last step (before the first: the initial state, at rest).
  const Truth& truth() const { return truth_; }
  std::int64_t tick() const { return tick_; }
  double dt_s() const { return dt_s_; }
  msgs::TimeNs dt_ns() const { return dt_ns_; }
  const AirframeParams& airframe() const { return airframe_; }
  const MotorMounts& motor_mounts() const { return mounts_; }
  double air_density_kgpm3() const { return air_density_; }

  CrashCause crash_cause() const { return crash_cause_; }
  // Why the crash latched, e.g. "hard touchdown at 9.90 m/s (limit 4.00 m/s) at t=1.004 s";
  // empty while not crashed. Formats on each call (allocates): not for the hot path.
  std::string CrashReason() const;

 private:
  void FillTruth(const Eigen::Vector3d& wind_W);
  bool TouchingGround() const;
  // The steady wind at a height above the ground, by the wind's profile.
  Eigen::Vector3d SteadyWindAt(double height_m) const;

  AirframeParams airframe_;
  double dt_s_;
  msgs::TimeNs dt_ns_;
  double inv_dt_;
  double gravity_;
  double air_density_;
  std::unique_ptr<BulletScene> scene_;
  std::array<Motor, msgs::kMotorCount> motors_;
  std::array<double, msgs::kMotorCount> motor_factor_{1.0, 1.0, 1.0, 1.0};
  MotorMounts mounts_;
  bool turbulence_enabled_;
  DrydenTurbulence turbulence_;
  WindParams wind_;
  Eigen::Vector3d steady_wind_W_;   // at the reference height
  Eigen::Vector3d quadratic_drag_;  // 0.5 rho Cd A per body axis, N/(m/s)^2
  double cos_crash_tilt_;
  std::int64_t tick_ = 0;
  Eigen::Vector3d v_prev_W_ = Eigen::Vector3d::Zero();
  CrashCause crash_cause_ = CrashCause::kNone;
  double crash_value_ = 0.0;  // the touchdown speed (m/s) or tilt (deg) that crashed it
  msgs::TimeNs crash_t_ = 0;
  Truth truth_;
};

}  // namespace boomerang::physics

#include "physics/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "physics/bullet_scene.h"

namespace boomerang::physics {

namespace {

constexpr double kDegToRad = 0.017453292519943295769;
constexpr double kRadToDeg = 57.295779513082320877;
// A manifold point this close to the plane (m) counts as touching. Resting contacts sit
// at about -1 mm; Bullet also keeps points a few cm before contact, which must not count.
constexpr double kContactDistanceM = 0.002;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

std::array<Motor, msgs::kMotorCount> MakeMotors(const MotorParams& params) {
  return {Motor(params), Motor(params), Motor(params), Motor(params)};
}

}  // namespace

World::World(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s, Rng turbulence_rng,
             const Eigen::Vector3d& p_W0, double yaw0_rad)
    : airframe_((ValidateParams("airframe", airframe), ValidateParams("environment", env), airframe)),
      dt_s_(dt_s),
      dt_ns_(msgs::FromSeconds(dt_s)),
      inv_dt_(1.0 / dt_s),
      gravity_(env.gravity_mps2),
      air_density_(AirDensity(env)),
      scene_(std::make_unique<BulletScene>(airframe, env, dt_s, p_W0, yaw0_rad)),
      motors_(MakeMotors(airframe.motor)),
      mounts_(MotorMountsFor(airframe)),
      turbulence_enabled_(env.turbulence.enabled),
      turbulence_(env.turbulence, dt_s, env.wind.direction_from_deg, turbulence_rng),
      wind_(env.wind),
      steady_wind_W_(SteadyWind_W(env.wind)),
      quadratic_drag_(0.5 * air_density_ * airframe.drag_coefficient * airframe.drag_area_m2),
      cos_crash_tilt_(std::cos(airframe.crash_tilt_deg * kDegToRad)) {
  if (dt_ns_ <= 0 || std::abs(static_cast<double>(dt_ns_) * 1e-9 - dt_s) > 1e-15) {
    throw std::invalid_argument("physics::World: dt_s must be a positive whole number of nanoseconds");
  }
  // The initial truth: at rest where we were placed, as if held (the accelerometer reads +g up).
  const btRigidBody& body = scene_->body();
  const btTransform& X = body.getCenterOfMassTransform();
  truth_.t = 0;
  truth_.p_WB = ToEigen(X.getOrigin());
  const btQuaternion q = X.getRotation();
  truth_.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  if (truth_.q_WB.w() < 0.0) truth_.q_WB.coeffs() = -truth_.q_WB.coeffs();
  truth_.specific_force_B = truth_.q_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, gravity_);
  truth_.wind_W = SteadyWindAt(p_W0.z());
  for (int i = 0; i < msgs::kMotorCount; ++i) truth_.motor_rpm[i] = motors_[i].rpm();
  truth_.on_ground = p_W0.z() <= kContactDistanceM;
}

Eigen::Vector3d World::SteadyWindAt(double height_m) const {
  if (wind_.profile == WindProfile::kUniform) return steady_wind_W_;
  return steady_wind_W_ * WindProfileFactor(wind_, height_m);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const Truth& World::Step(const std::array<double, msgs::kMotorCount>& motor_power) {
  btRigidBody& body = scene_->body();
  const btMatrix3x3& R_WB = body.getCenterOfMassTransform().getBasis();
  const btVector3& v_WB = body.getLinearVelocity();

  // The steady wind at the body's height (the ground plane is z = 0).
  const double height = body.getCenterOfMassPosition().z();
  const Eigen::Vector3d steady_W = SteadyWindAt(height);
  Eigen::Vector3d wind_W = steady_W;
  if (turbulence_enabled_) {
    // The filter reads the airspeed only when it refreshes its coefficients (every 10 ms).
    const double airspeed = turbulence_.refresh_due() ? (ToEigen(v_WB) - steady_W).norm() : 0.0;
    wind_W += turbulence_.Step(height, airspeed);
  }

  // Each motor's thrust acts at its own arm, so differential thrust makes the roll and
  // pitch torques: the thrust (0, 0, f) at the hub p_BM = (x, y, z) has the moment
  // p_BM x (0, 0, f) = (y f, -x f, 0) about the centre of mass. The moments and the
  // propellers' reaction torques about z_B are summed in the body frame and rotated into
  // the world once: the same force and torque as a Bullet applyForce per arm (which
  // rotates each arm into the world and crosses it there), up to the order of the sums.
  double thrust = 0.0;
  btVector3 torque_B(0.0, 0.0, 0.0);
  for (int i = 0; i < msgs::kMotorCount; ++i) {
    Motor& motor = motors_[i];
    motor.Step(motor_power[i], dt_s_);
    // (A healthy motor's factor is exactly 1: the products are the unfaulted values.)
    const double f = motor.Thrust() * motor_factor_[i];
    const Eigen::Vector3d& p_BM = mounts_[i].p_BM;
    thrust += f;
    torque_B.setX(torque_B.x() + p_BM.y() * f);
    torque_B.setY(torque_B.y() - p_BM.x() * f);
    torque_B.setZ(torque_B.z() - mounts_[i].spin_direction * motor.ReactionTorque() * motor_factor_[i]);
  }
  body.applyTorque(R_WB * torque_B);

  // Drag on the velocity relative to the air, per body axis. v * R is R^T v. It and the
  // thrust (along z_B) make one central force, rotated into the world once.
  const btVector3 v_air_B = (v_WB - ToBt(wind_W)) * R_WB;
  const double airspeed = v_air_B.length();
  const Eigen::Vector3d& lin = airframe_.linear_drag_n_per_mps;
  const btVector3 force_B(-(lin.x() + quadratic_drag_.x() * airspeed) * v_air_B.x(),
                          -(lin.y() + quadratic_drag_.y() * airspeed) * v_air_B.y(),
                          thrust - (lin.z() + quadratic_drag_.z() * airspeed) * v_air_B.z());
  body.applyCentralForce(R_WB * force_B);

  scene_->Step();
  ++tick_;
  FillTruth(wind_W);
  return truth_;
}

bool World::TouchingGround() const {
  const btRigidBody* body = &scene_->body();
  const btRigidBody* ground = &scene_->ground();
  btCollisionDispatcher& dispatcher = scene_->dispatcher();
  const int manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    if (!((a == body && b == ground) || (a == ground && b == body))) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      if (manifold->getContactPoint(c).getDistance() <= kContactDistanceM) return true;
    }
  }
  return false;
}

void World::FillTruth(const Eigen::Vector3d& wind_W) {
  const btRigidBody& body = scene_->body();
  const btTransform& X = body.getCenterOfMassTransform();
  const btMatrix3x3& R_WB = X.getBasis();

  truth_.t = tick_ * dt_ns_;
  truth_.p_WB = ToEigen(X.getOrigin());
  const btQuaternion q = X.getRotation();
  truth_.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  if (truth_.q_WB.w() < 0.0) truth_.q_WB.coeffs() = -truth_.q_WB.coeffs();  // one hemisphere
  const Eigen::Vector3d v_WB = ToEigen(body.getLinearVelocity());
  truth_.v_WB = v_WB;
  truth_.w_WB_B = ToEigen(body.getAngularVelocity() * R_WB);
  truth_.a_WB = (v_WB - v_prev_W_) * inv_dt_;
  const btVector3 a_minus_g(truth_.a_WB.x(), truth_.a_WB.y(), truth_.a_WB.z() + gravity_);
  truth_.specific_force_B = ToEigen(a_minus_g * R_WB);
  truth_.wind_W = wind_W;
  for (int i = 0; i < msgs::kMotorCount; ++i) truth_.motor_rpm[i] = motors_[i].rpm();
  truth_.on_ground = TouchingGround();

  if (crash_cause_ == CrashCause::kNone && truth_.on_ground) {
    // The speed it came in at: before the contact stopped it this step.
    const double descent = std::max(-v_prev_W_.z(), -v_WB.z());
    const double cos_tilt = R_WB[2][2];  // z_B . z_W
    if (descent > airframe_.crash_speed_mps) {
      crash_cause_ = CrashCause::kHardTouchdown;
      crash_value_ = descent;
    } else if (cos_tilt < cos_crash_tilt_) {
      crash_cause_ = CrashCause::kTippedOver;
      crash_value_ = std::acos(std::max(-1.0, std::min(1.0, cos_tilt))) * kRadToDeg;
    }
    if (crash_cause_ != CrashCause::kNone) crash_t_ = truth_.t;
  }
  truth_.crashed = crash_cause_ != CrashCause::kNone;
  v_prev_W_ = v_WB;
}

std::string World::CrashReason() const {
  char text[160];
  switch (crash_cause_) {
    case CrashCause::kNone:
      return {};
    case CrashCause::kHardTouchdown:
      std::snprintf(text, sizeof text, "hard touchdown at %.2f m/s (limit %.2f m/s) at t=%.3f s", crash_value_,
                    airframe_.crash_speed_mps, msgs::ToSeconds(crash_t_));
      return text;
    case CrashCause::kTippedOver:
      std::snprintf(text, sizeof text, "tipped over to %.1f deg on the ground (limit %.1f deg) at t=%.3f s",
                    crash_value_, airframe_.crash_tilt_deg, msgs::ToSeconds(crash_t_));
      return text;
  }
  return {};
}

}  // namespace boomerang::physics

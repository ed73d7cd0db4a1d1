#pragma once
// The Bullet world both physics::World and BareBulletWorld step: a static ground plane
// z = 0 and one box body, nothing else. Keeping the construction in one place makes the
// benchmark floor the same world that the flight dynamics use.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <memory>

#include "physics/airframe.h"
#include "physics/environment.h"

namespace boomerang::physics {

class BulletScene {
 public:
  // p_W0: x, y of the ground point under the centre of mass; z the height of the box's
  // bottom above the ground (0 = resting on it). yaw0_rad: heading about +z (0 = body x east).
  BulletScene(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s, const Eigen::Vector3d& p_W0,
              double yaw0_rad);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  // Exactly one internal step of dt: maxSubSteps = 0 makes Bullet use dt as its fixed step.
  void Step() { world_->stepSimulation(dt_s_, 0); }

  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }
  const btRigidBody& ground() const { return *ground_; }
  btCollisionDispatcher& dispatcher() { return *dispatcher_; }
  double dt_s() const { return dt_s_; }

 private:
  double dt_s_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btStaticPlaneShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::unique_ptr<btBoxShape> box_shape_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace boomerang::physics

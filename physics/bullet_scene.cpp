#include "physics/bullet_scene.h"

#include <cmath>
#include <stdexcept>

namespace boomerang::physics {

namespace {

// The plane's bounding box is infinite, so Bullet runs the box-plane narrowphase every
// step even at 100 m; with the multipoint perturbation below that costs ~250 ns a step.
// Skip the pair while the box is well clear of the ground. This is safe: on the way up
// the narrowphase ran every step through the first metres and dropped the contact
// points (beyond ~2 cm), so no stale contact is left behind.
constexpr double kNarrowphaseClearanceM = 0.5;

void NearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  const auto* object0 = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const btBroadphaseProxy* moving = object0->isStaticObject() ? pair.m_pProxy1 : pair.m_pProxy0;
  if (moving->m_aabbMin.z() > kNarrowphaseClearanceM) return;
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

}  // namespace

BulletScene::BulletScene(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s,
                         const Eigen::Vector3d& p_W0, double yaw0_rad)
    : dt_s_(dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("physics: dt_s must be > 0");
  if (!(airframe.mass_kg > 0.0) || !(airframe.inertia_kgm2.minCoeff() > 0.0) ||
      !(airframe.collision_box_m.minCoeff() > 0.0)) {
    throw std::invalid_argument("physics: mass, inertia and collision box must be > 0");
  }
  // Two bodies need a handful of manifolds and algorithms, not Bullet's default 4096 of each.
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 16;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>(info);
  // Box on plane: by default Bullet adds one contact point (the deepest corner) per step,
  // so a box set down flat rests on one corner first and rocks. Perturbing the box finds
  // all touching corners in one pass.
  collision_config_->setPlaneConvexMultipointIterations();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  dispatcher_->setNearCallback(NearCallback);
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                     collision_config_.get());
  world_->setGravity(btVector3(0.0, 0.0, -env.gravity_mps2));
  {
    btContactSolverInfo& solver = world_->getSolverInfo();
    // Push penetrations out positionally (split impulse) at any depth: the default only
    // does so past 4 cm and otherwise turns the error into velocity, which makes a hard
    // landing bounce off a restitution-0 ground.
    solver.m_splitImpulsePenetrationThreshold = 0.0;
    // Resting on four corners with Bullet's default 10 iterations, the box still creeps
    // (~1e-4 m and ~1e-4 rad of yaw over 5 s); 20 iterations bring that to ~1e-7 m and
    // ~1e-8 rad. They cost only while touching the ground (~3.5 us a step instead of ~2.3).
    solver.m_numIterations = 20;
  }

  ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0);
  {
    btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, ground_shape_.get());
    ci.m_friction = env.ground_friction;
    ci.m_restitution = 0.0;
    ground_ = std::make_unique<btRigidBody>(ci);
  }
  world_->addRigidBody(ground_.get());

  const Eigen::Vector3d half = 0.5 * airframe.collision_box_m;
  box_shape_ = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
  {
    const btVector3 inertia(airframe.inertia_kgm2.x(), airframe.inertia_kgm2.y(), airframe.inertia_kgm2.z());
    btRigidBody::btRigidBodyConstructionInfo ci(airframe.mass_kg, nullptr, box_shape_.get(), inertia);
    ci.m_friction = airframe.contact_friction;
    ci.m_restitution = 0.0;
    btTransform start;
    start.setIdentity();
    start.setOrigin(btVector3(p_W0.x(), p_W0.y(), p_W0.z() + half.z()));
    start.setRotation(btQuaternion(btVector3(0.0, 0.0, 1.0), yaw0_rad));
    ci.m_startWorldTransform = start;
    body_ = std::make_unique<btRigidBody>(ci);
  }
  // The given diagonal inertia, not the box's own: the mass is not spread like a solid box.
  body_->setMassProps(airframe.mass_kg,
                      btVector3(airframe.inertia_kgm2.x(), airframe.inertia_kgm2.y(), airframe.inertia_kgm2.z()));
  body_->updateInertiaTensor();
  // A drone resting on the ground must still answer its motors: never sleep.
  body_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(body_.get());
}

BulletScene::~BulletScene() {
  world_->removeRigidBody(body_.get());
  world_->removeRigidBody(ground_.get());
}

}  // namespace boomerang::physics

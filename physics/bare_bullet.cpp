#include "physics/bare_bullet.h"

#include "physics/bullet_scene.h"

namespace boomerang::physics {

BareBulletWorld::BareBulletWorld(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s,
                                 const Eigen::Vector3d& p_W0, double yaw0_rad, const Eigen::Vector3d& w_W0)
    : scene_(std::make_unique<BulletScene>(airframe, env, dt_s, p_W0, yaw0_rad)) {
  scene_->body().setAngularVelocity(btVector3(w_W0.x(), w_W0.y(), w_W0.z()));
}

BareBulletWorld::~BareBulletWorld() = default;
BareBulletWorld::BareBulletWorld(BareBulletWorld&&) noexcept = default;
BareBulletWorld& BareBulletWorld::operator=(BareBulletWorld&&) noexcept = default;

void BareBulletWorld::Step() { scene_->Step(); }

Eigen::Vector3d BareBulletWorld::w_WB() const {
  const btVector3& w = scene_->body().getAngularVelocity();
  return Eigen::Vector3d(w.x(), w.y(), w.z());
}

Eigen::Vector3d BareBulletWorld::p_WB() const {
  const btVector3& p = scene_->body().getCenterOfMassPosition();
  return Eigen::Vector3d(p.x(), p.y(), p.z());
}

}  // namespace boomerang::physics

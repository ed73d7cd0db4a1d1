#pragma once
// The benchmark floor: the same Bullet world as physics::World (ground plane, one box
// body, same dt, same solver settings) stepped with nothing else: no motors, drag,
// wind or truth. Only gravity and ground contact act.
//
// By default the body starts 1000 km up and falls freely (it would take ~450 s to reach
// the ground), which is the fair floor for a drone in flight: resting on the ground
// costs Bullet's contact solver ~3.5 us a step instead of ~0.55 us. Pass p_W0 to choose.
//
// w_W0 starts the body turning (rad/s, world frame; no damping, so it keeps turning): a
// turning body costs Bullet more than a still one, because its exponential-map
// integration then evaluates sin and cos (three times a step), which a body at rest
// skips. A flying drone always turns a little.
#include <Eigen/Core>
#include <memory>

#include "physics/airframe.h"
#include "physics/environment.h"

namespace boomerang::physics {

class BulletScene;

class BareBulletWorld {
 public:
  BareBulletWorld(const AirframeParams& airframe, const EnvironmentParams& env, double dt_s,
                  const Eigen::Vector3d& p_W0 = Eigen::Vector3d(0.0, 0.0, 1.0e6), double yaw0_rad = 0.0,
                  const Eigen::Vector3d& w_W0 = Eigen::Vector3d::Zero());
  ~BareBulletWorld();
  BareBulletWorld(BareBulletWorld&&) noexcept;
  BareBulletWorld& operator=(BareBulletWorld&&) noexcept;

  void Step();
  // Position of the body's centre of mass, ENU m (so a benchmark can keep the result alive).
  Eigen::Vector3d p_WB() const;
  // Angular velocity of the body, world frame, rad/s.
  Eigen::Vector3d w_WB() const;

 private:
  std::unique_ptr<BulletScene> scene_;
};

}  // namespace boomerang::physics

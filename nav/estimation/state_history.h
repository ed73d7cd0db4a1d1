#pragma once
// A short, fixed-size history of the nominal kinematic state, so that a measurement
// stamped in the past (GPS latency, camera processing) is compared with the state the
// vehicle had when it was measured. No heap: a ring of kCapacity entries.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "rig/base/msgs/time.h"

namespace boomerang::nav {

struct KinematicState {
  msgs::TimeNs t = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

class StateHistory {
 public:
  static constexpr int kCapacity = 256;

  void Clear();
  // Appends a state; times must not decrease. The oldest entry falls out when full.
  void Push(const KinematicState& s);
  int size() const { return size_; }
  // Entries as corrected by every Shift so far (values, not references: see Shift).
  KinematicState newest() const { return At(size_ - 1); }
  KinematicState oldest() const { return At(0); }
  msgs::TimeNs newest_t() const { return Raw(size_ - 1).t; }

  // The state at time t, interpolated between the two entries around it (slerp for the
  // attitude). Before the oldest entry it extrapolates the oldest with its velocity;
  // after the newest it extrapolates the newest. Requires size() > 0.
  KinematicState Interpolate(msgs::TimeNs t) const;

  // Linear blend of two states at t in [a.t, b.t], a.t < b.t (slerp for the attitude).
  static KinematicState Blend(const KinematicState& a, const KinematicState& b, msgs::TimeNs t);

  // Applies a correction to every entry as a constant offset: p += dp, v += dv and a
  // world-frame rotation dq_W (q <- dq_W * q). Keeps past states consistent with the
  // corrected present, so a later delayed measurement does not re-apply it. O(1): the
  // ring keeps the entries as pushed and one running correction, applied when an entry
  // is read (Push stores a new state with the running correction taken out).
  void Shift(const Eigen::Vector3d& dp, const Eigen::Vector3d& dv, const Eigen::Quaterniond& dq_W);

 private:
  // i = 0 is the oldest. Raw: as stored, before the running correction.
  const KinematicState& Raw(int i) const { return ring_[static_cast<std::size_t>((head_ + i) % kCapacity)]; }
  KinematicState At(int i) const;

  std::array<KinematicState, kCapacity> ring_{};
  int head_ = 0;  // index of the oldest entry
  int size_ = 0;
  // Running correction: an entry reads as p + dp_, v + dv_, dq_ * q.
  Eigen::Vector3d dp_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond dq_ = Eigen::Quaterniond::Identity();
};

}  // namespace boomerang::nav

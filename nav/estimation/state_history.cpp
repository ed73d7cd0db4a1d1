#include "nav/estimation/state_history.h"

namespace boomerang::nav {

void StateHistory::Clear() {
  size_ = 0;
  head_ = 0;
  dp_.setZero();
  dv_.setZero();
  dq_.setIdentity();
}

void StateHistory::Push(const KinematicState& s) {
  if (size_ == 0) {
    // Nothing left to correct: drop the running correction so it cannot grow without bound.
    dp_.setZero();
    dv_.setZero();
    dq_.setIdentity();
  }
  KinematicState raw;
  raw.t = s.t;
  raw.p_W = s.p_W - dp_;
  raw.v_W = s.v_W - dv_;
  raw.q_WB = (dq_.conjugate() * s.q_WB).normalized();
  if (size_ < kCapacity) {
    ring_[static_cast<std::size_t>((head_ + size_) % kCapacity)] = raw;
    ++size_;
  } else {
    ring_[static_cast<std::size_t>(head_)] = raw;
    head_ = (head_ + 1) % kCapacity;
  }
}

KinematicState StateHistory::At(int i) const {
  const KinematicState& raw = Raw(i);
  KinematicState s;
  s.t = raw.t;
  s.p_W = raw.p_W + dp_;
  s.v_W = raw.v_W + dv_;
  s.q_WB = (dq_ * raw.q_WB).normalized();
  return s;
}

KinematicState StateHistory::Interpolate(msgs::TimeNs t) const {
  auto extrapolate = [t](const KinematicState& s) {
    KinematicState out = s;
    out.t = t;
    out.p_W = s.p_W + s.v_W * msgs::ToSeconds(t - s.t);
    return out;
  };
  if (t <= Raw(0).t) return extrapolate(At(0));
  if (t >= Raw(size_ - 1).t) return extrapolate(At(size_ - 1));
  // Binary search for the last entry at or before t.
  int lo = 0;
  int hi = size_ - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (Raw(mid).t <= t) lo = mid;
    else hi = mid;
  }
  return Blend(At(lo), At(hi), t);
}

KinematicState StateHistory::Blend(const KinematicState& a, const KinematicState& b, msgs::TimeNs t) {
  const double s = static_cast<double>(t - a.t) / static_cast<double>(b.t - a.t);
  KinematicState out;
  out.t = t;
  out.p_W = a.p_W + s * (b.p_W - a.p_W);
  out.v_W = a.v_W + s * (b.v_W - a.v_W);
  out.q_WB = a.q_WB.slerp(s, b.q_WB);
  return out;
}

void StateHistory::Shift(const Eigen::Vector3d& dp, const Eigen::Vector3d& dv, const Eigen::Quaterniond& dq_W) {
  dp_ += dp;
  dv_ += dv;
  dq_ = (dq_W * dq_).normalized();
}

}  // namespace boomerang::nav

#include "physics/sensors/jammer.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace boomerang::physics {

Jammer::Jammer(const JammerParams& params) : params_(params) {
  ValidateParams("jammer", params);
  // Times in ns must fit an int64 (about 292 years): a later end is never.
  constexpr double kMaxTimeS = 9.0e9;
  switch_distance2_ = params.switch_on_distance_m * params.switch_on_distance_m;
  start_ns_ = msgs::FromSeconds(params.start_time_s);
  end_ns_ =
      params.end_time_s > kMaxTimeS ? std::numeric_limits<std::int64_t>::max() : msgs::FromSeconds(params.end_time_s);
}

bool Jammer::IsJamming(const Eigen::Vector3d& p_W, msgs::TimeNs t) const {
  if (!params_.enabled || t < start_ns_ || t >= end_ns_) return false;
  if (params_.switch_on_distance_m > 0.0 && (switched_on_ns_ < 0 || t < switched_on_ns_)) return false;
  const double dx = p_W.x() - params_.center_W.x();
  const double dy = p_W.y() - params_.center_W.y();
  return dx * dx + dy * dy <= params_.radius_m * params_.radius_m;
}

}  // namespace boomerang::physics

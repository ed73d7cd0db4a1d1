#include "physics/sensors/jammer.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "physics/sensors/param_check.h"

namespace boomerang::physics {

Jammer::Jammer(const JammerParams& params) : params_(params) {
  constexpr const char* kName = "jammer";
  if (!params.center_W.allFinite()) throw std::invalid_argument("jammer.center_W must be finite");
  RequireNonNegativeFinite(kName, "radius_m", params.radius_m);
  // Times in ns must fit an int64 (about 292 years).
  constexpr double kMaxTimeS = 9.0e9;
  RequireInRange(kName, "start_time_s", params.start_time_s, 0.0, kMaxTimeS);
  if (!(params.end_time_s >= params.start_time_s)) {
    throw std::invalid_argument("jammer.end_time_s = " + std::to_string(params.end_time_s) +
                                " must be >= start_time_s = " + std::to_string(params.start_time_s));
  }
  RequireNonNegativeFinite(kName, "switch_on_distance_m", params.switch_on_distance_m);
  if (!params.switch_on_origin_W.allFinite()) throw std::invalid_argument("jammer.switch_on_origin_W must be finite");
  switch_distance2_ = params.switch_on_distance_m * params.switch_on_distance_m;
  start_ns_ = msgs::FromSeconds(params.start_time_s);
  end_ns_ = params.end_time_s > kMaxTimeS ? std::numeric_limits<std::int64_t>::max()
                                           : msgs::FromSeconds(params.end_time_s);
}

bool Jammer::IsJamming(const Eigen::Vector3d& p_W, msgs::TimeNs t) const {
  if (!params_.enabled || t < start_ns_ || t >= end_ns_) return false;
  if (params_.switch_on_distance_m > 0.0 && (switched_on_ns_ < 0 || t < switched_on_ns_)) return false;
  const double dx = p_W.x() - params_.center_W.x();
  const double dy = p_W.y() - params_.center_W.y();
  return dx * dx + dy * dy <= params_.radius_m * params_.radius_m;
}

}  // namespace boomerang::physics

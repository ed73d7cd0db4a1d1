#include "physics/sensors/gps_spoofer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace boomerang::physics {

GpsSpoofer::GpsSpoofer(const GpsSpooferParams& params) : params_(params) { ValidateParams("spoofer", params); }

Eigen::Vector2d GpsSpoofer::OffsetAt(msgs::TimeNs t) const {
  if (!params_.enabled) return Eigen::Vector2d::Zero();
  const double since = msgs::ToSeconds(t) - params_.start_time_s;
  if (since < 0.0) return Eigen::Vector2d::Zero();
  const double f = params_.ramp_s > 0.0 ? std::min(1.0, since / params_.ramp_s) : 1.0;
  return f * params_.offset_m;
}

msgs::GpsFix GpsSpoofer::Apply(const msgs::GpsFix& fix) const {
  if (!params_.enabled || !fix.has_fix) return fix;
  msgs::GpsFix out = fix;
  out.p_W.head<2>() += OffsetAt(fix.t_sample);
  const double since = msgs::ToSeconds(fix.t_sample) - params_.start_time_s;
  if (params_.ramp_s > 0.0 && since >= 0.0 && since < params_.ramp_s)
    out.v_W.head<2>() += params_.offset_m / params_.ramp_s;
  return out;
}

}  // namespace boomerang::physics

#pragma once
// A map fix: matching, alignment, the gate and the fix's uncertainty
// (nav/localization/map_localizer.h).
#include "nav/localization/feature_matcher_params.h"
#include "nav/localization/ground_alignment_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct MapLocalizerParams {
  MatchParams match;  // match.gate_radius_m is the least gate
  AlignmentParams alignment;
  // The gate widens with the prediction's uncertainty: gate_sigmas * sigma + the least
  // gate, capped at max_gate_m.
  double gate_sigmas = 3.0;
  double max_gate_m = 60.0;
  // Floors of the fix's 1-sigma: what the statistics of the inliers cannot show (map
  // error from the GPS it was built with, attitude error), m and rad.
  double min_position_sigma_m = 0.7;
  double min_yaw_sigma_rad = 0.01;
  // The inliers' statistical 1-sigma is multiplied by this (their errors are not
  // independent: one attitude error moves them all).
  double sigma_inflation = 3.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Inline(match, "match_");
    a->Inline(alignment);
    a->Visit("gate_sigmas", gate_sigmas, "", Range::Between(0, 100));
    a->Visit("max_gate_m", max_gate_m, "m", Range::Above(0, 500));
    a->Visit("min_position_sigma_m", min_position_sigma_m, "m", Range::Positive());
    a->Visit("min_yaw_sigma_rad", min_yaw_sigma_rad, "rad", Range::Positive());
    a->Visit("sigma_inflation", sigma_inflation, "", Range::AtLeast(1));
  }
};

}  // namespace boomerang::nav

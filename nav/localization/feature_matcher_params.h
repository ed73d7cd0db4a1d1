#pragma once
// Matching ground features to map points: the gate, the descriptor distance, Lowe's ratio
// (nav/localization/feature_matcher.h).

#include "rig/base/params.h"

namespace boomerang::nav {

struct MatchParams {
  // Candidates lie within this distance of the predicted ground position, m.
  double gate_radius_m = 12.0;
  // Best match differs by at most this many bits (of 256).
  int max_hamming = 64;
  // Lowe's ratio: best distance < ratio * second best; 1 turns the test off.
  double ratio = 0.8;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gate_radius_m", gate_radius_m, "m", Range::Above(0, 500));
    a->Visit("max_hamming", max_hamming, "bits", Range::Between(0, 256));
    a->Visit("ratio", ratio, "", Range::Above(0, 1));
  }
};

}  // namespace boomerang::nav

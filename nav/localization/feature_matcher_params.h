#pragma once
// Matching ground features to map points: the gate, the descriptor distance, Lowe's ratio
// (nav/localization/feature_matcher.h).

namespace boomerang::nav {

struct MatchParams {
  // Candidates lie within this distance of the predicted ground position, m. (0, 500].
  double gate_radius_m = 12.0;
  // Best match differs by at most this many bits (of 256). [0, 256].
  int max_hamming = 64;
  // Lowe's ratio: best distance < ratio * second best. (0, 1]; 1 turns the test off.
  double ratio = 0.8;
};

}  // namespace boomerang::nav

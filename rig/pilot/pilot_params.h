#pragma once
// The scenario's `pilot:` section (docs/pilot.md): who flies the sticks before the jam.
// Without it, nobody: every RC frame is `auto` with the sticks centred and the mission
// flies its route.
#include <Eigen/Core>
#include <string>

#include "rig/base/params.h"

namespace boomerang::rig {

enum class StickInterpolation { kLinear, kStep };

inline const EnumNames<StickInterpolation> kStickInterpolationNames = {{"linear", StickInterpolation::kLinear},
                                                                       {"step", StickInterpolation::kStep}};

// A synthetic pilot for Monte Carlo (rig/pilot/pilot_model.h): a seeded, plausible
// outbound flight of legs, turns, loops and height changes inside an area, flown in
// position mode with a human's reaction lag and stick noise. Its knobs are `trials: vary`
// variables (pilot_path_length_m, pilot_turniness, pilot_speed_mps, pilot_altitude_min_m,
// pilot_altitude_max_m).
struct PilotModelParams {
  bool enabled = false;
  double path_length_m = 1200.0;  // the outbound path, take-off climb not counted, m
  // 0: straight legs; 1: every leg turns by up to about 90 deg (the heading change's
  // standard deviation is turniness x 90 deg) and half of them end in a loop.
  double turniness = 0.5;
  double speed_mps = 6.0;        // each leg's speed is drawn in [0.6, 1] of this (<= control.manual.max_speed_mps)
  double altitude_min_m = 80.0;  // the band the cruise heights are drawn in, m above take-off
  double altitude_max_m = 130.0;
  double leg_min_m = 100.0;  // a leg's length, m
  double leg_max_m = 300.0;
  double turn_rate_dps = 10.0;  // the yaw rate of a turn, deg/s
  double loop_radius_min_m = 50.0;
  double loop_radius_max_m = 100.0;
  double height_change_probability = 0.3;  // per leg: climb or sink to a new height in the band
  double reaction_lag_s = 0.3;             // each stick move comes this late, times U(0.5, 1.5)
  double stick_noise = 0.04;               // a thumb's tremor on roll and pitch: standard deviation
  double stick_noise_tau_s = 1.0;          // ... and its correlation time, s
  // The area the path stays in (world frame, m): a pilot flies where it can see, and
  // the camera maps only what the world covers. Required.
  Eigen::Vector2d area_min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d area_max_m = Eigen::Vector2d::Zero();
  // The scenario's jammer switches on when the planned path ends (its start_time_s
  // raised to then): "jammed far out", wherever the path went.
  bool jammer_at_end = true;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("path_length_m", path_length_m, "m", Range::Positive());
    a->Visit("turniness", turniness, "", Range::Between(0, 1));
    a->Visit("speed_mps", speed_mps, "m/s", Range::Positive());
    a->Visit("altitude_min_m", altitude_min_m, "m", Range::Above(20, 5000));
    a->Visit("altitude_max_m", altitude_max_m, "m", Range::Above(20, 5000));
    a->Check(altitude_max_m >= altitude_min_m, "altitude_max_m", "must not be below altitude_min_m");
    a->Visit("leg_min_m", leg_min_m, "m", Range::Positive());
    a->Visit("leg_max_m", leg_max_m, "m", Range::Positive());
    a->Check(leg_max_m >= leg_min_m, "leg_max_m", "must not be below leg_min_m");
    a->Visit("turn_rate_dps", turn_rate_dps, "deg/s", Range::Between(1, 90));
    a->Visit("loop_radius_min_m", loop_radius_min_m, "m", Range::Positive());
    a->Visit("loop_radius_max_m", loop_radius_max_m, "m", Range::Positive());
    a->Check(loop_radius_max_m >= loop_radius_min_m, "loop_radius_max_m", "must not be below loop_radius_min_m");
    a->Visit("height_change_probability", height_change_probability, "", Range::Between(0, 1));
    a->Visit("reaction_lag_s", reaction_lag_s, "s", Range::Between(0, 5));
    a->Visit("stick_noise", stick_noise, "", Range::Between(0, 0.5));
    a->Visit("stick_noise_tau_s", stick_noise_tau_s, "s", Range::Positive());
    a->Visit("area_min_m", area_min_m, "m", Range::Any());
    a->Visit("area_max_m", area_max_m, "m", Range::Any());
    a->Visit("jammer_at_end", jammer_at_end);
  }
};

struct PilotParams {
  // A scripted pilot: the stick timeline (rig/pilot/stick_timeline.h), a CSV file relative
  // to the scenario. Empty: none.
  std::string timeline;
  StickInterpolation interpolation = StickInterpolation::kLinear;
  // Or a synthetic one (not both).
  PilotModelParams model;

  bool enabled() const { return !timeline.empty() || model.enabled; }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("timeline", timeline);
    a->Enum("interpolation", interpolation, kStickInterpolationNames);
    a->Section("model", model);
  }
};

}  // namespace boomerang::rig

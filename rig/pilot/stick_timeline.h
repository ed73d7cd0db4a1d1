#pragma once
// A pilot's sticks as data (issue 19; docs/pilot.md): a CSV timeline with the header
//
//   t_ns,roll,pitch,yaw,throttle,mode,return
//
// t_ns integer nanoseconds of sim time, strictly increasing; the sticks in -1..1 (the
// RC frame's convention, rig/base/msgs/sensors.h); mode one of stabilized, altitude,
// position; return 0 or 1. Lines starting with '#' and blank lines are skipped. A recorded
// or hand-written manual flight played from it is a reproducible regression test.
//
// Between rows the sticks are interpolated (linearly, or held: step); the mode and the
// return switch are always held from the last row at or before t. Before the first row
// the first row holds, after the last the last.
#include <string>
#include <vector>

#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"
#include "rig/pilot/pilot_params.h"

namespace boomerang::rig {

struct StickRow {
  msgs::TimeNs t = 0;
  double roll = 0.0, pitch = 0.0, yaw = 0.0, throttle = 0.0;
  msgs::ManualMode mode = msgs::ManualMode::kStabilized;
  bool return_switch = false;
};

class StickTimeline {
 public:
  // Reads a file; any error (a missing column, a time not after the last, a stick out of
  // range, an unknown mode, a missing file) is a BadInput naming the file, the line and
  // the column ("sticks.csv:12: column 'pitch': ...").
  static StickTimeline Load(const std::string& path);
  // The same from text; `name` stands for the file in errors.
  static StickTimeline Parse(const std::string& text, const std::string& name);
  // Rows made in code (a synthetic pilot's), under a file's rules: at least one, times
  // increasing, sticks in -1..1, a manual mode. Throws std::invalid_argument otherwise.
  static StickTimeline FromRows(std::vector<StickRow> rows);

  // The sticks, the mode and the switch at t (link_ok and t_sample left to the caller).
  msgs::RcFrame At(msgs::TimeNs t, StickInterpolation interpolation) const;
  const std::vector<StickRow>& rows() const { return rows_; }
  msgs::TimeNs end() const { return rows_.back().t; }

  // The CSV text of rows (what a recorded flight writes; Parse reads it back bit for bit).
  static std::string Format(const std::vector<StickRow>& rows);

 private:
  explicit StickTimeline(std::vector<StickRow> rows) : rows_(std::move(rows)) {}
  std::vector<StickRow> rows_;  // never empty
};

// "stabilized", "altitude", "position" (and "auto" for kAuto).
const char* ManualModeName(msgs::ManualMode mode);

}  // namespace boomerang::rig

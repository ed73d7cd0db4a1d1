#pragma once
// One trial: the fixed-order loop of docs/architecture.md ("one tick") over a scenario and a seed.
//   each tick: 1 physics step, 2 sensors due, 3 camera (later), 4 nav tasks due,
//   5 record and metrics.
// Same scenario + seed + binary => the same state_hash and the same recorded bytes.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rig/base/msgs/nav_report.h"
#include "rig/ending.h"
#include "rig/faults/fault_injector.h"
#include "rig/pilot/stick_timeline.h"
#include "rig/pilot/transmitter.h"
#include "rig/scenario.h"
#include "rig/timing_log.h"
#include "rig/trajectory_recorder.h"
#include "rig/vision_log.h"

namespace boomerang::rig {

struct TrialResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string outcome;         // landed, crashed, timeout, aborted
  std::string outcome_reason;  // one line, for people
  Ending ending;               // where it ended: home, short (why) or fly_away
  std::string state_hash;      // hex of the truth hash over every tick
  double sim_time_s = 0.0;
  double home_error_m = 0.0;                         // horizontal distance from take-off at the end
  Eigen::Vector2d home_W = Eigen::Vector2d::Zero();  // the take-off point, world
  std::int64_t ticks = 0;
  nlohmann::json metrics;
  std::vector<msgs::MissionEvent> events;
  std::vector<FaultRecord> faults;        // each injected fault: when, how big, when noticed
  std::vector<FaultEvent> fault_events;   // their starts and ends
  std::vector<TrajectoryRow> trajectory;  // world frame
  std::int64_t camera_frames = 0;
  std::string camera_backend;                 // the EGL backend that drew them
  std::string video_path;                     // where the video went, if one was asked for
  std::vector<Eigen::Vector2d> map_points_W;  // the nav's ground map at the end, world frame
  std::vector<VisionLogRow> vision_log;       // one row per frame the nav received
  std::vector<TimingRow> timing;              // timing.csv: frames and link messages (camera on)
  std::vector<StickRow> pilot_rows;           // the synthetic pilot's sticks (pilot.csv), empty otherwise
};

struct TrialOptions {
  bool record_trajectory = true;
  // Write the camera stream here (.mp4, or .avi where no MP4 encoder exists); turns the
  // camera on even if the scenario has it off.
  std::string video_path;
  // A ground map from an earlier flight (GridMap file) for the nav to start with, and
  // where to save the nav's map at the end. Empty: none.
  std::string map_in;
  std::string map_out;
  // A pilot from outside the scenario (a gamepad, rig/pilot/gamepad.h), in place of the
  // scenario's `pilot:`; asked once per RC frame. Null: the scenario's.
  std::shared_ptr<Transmitter> transmitter;
};

class Trial {
 public:
  Trial(const Scenario& scenario, std::uint64_t seed, TrialOptions options = {});
  ~Trial();
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  // Runs to the end (landed, crashed, aborted or the time limit).
  TrialResult Run();

  // One tick; false once the trial has ended. For benchmarks, tests and live flying.
  bool Step();
  // The sim time of the last tick.
  msgs::TimeNs now() const;
  TrialResult Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace boomerang::rig

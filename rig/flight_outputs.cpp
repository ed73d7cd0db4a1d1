#include "rig/flight_outputs.h"

#include "rig/pilot/stick_timeline.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "rig/trajectory_plot.h"

namespace boomerang::rig {

nlohmann::json FaultsJson(const std::vector<FaultRecord>& faults) {
  nlohmann::json list = nlohmann::json::array();
  for (const FaultRecord& f : faults) {
    nlohmann::json j;
    j["name"] = f.name;
    j["component"] = NameOf(kFaultComponentNames, f.component);
    j["type"] = NameOf(kFaultTypeNames, f.type);
    if (f.component == FaultComponent::kMotor) j["motor"] = f.motor;
    j["severity"] = f.severity;
    j["size"] = f.size;
    j["start_s"] = f.start_s;
    j["started"] = f.started;
    j["end_s"] = f.end_s;
    j["effective"] = f.effective_at_s >= 0.0;
    j["effective_at_s"] = f.effective_at_s;
    j["detected"] = f.detected_at_s >= 0.0;
    j["detected_at_s"] = f.detected_at_s;
    if (f.detected_at_s >= 0.0) {
      // From when it first acted (a latent fault's wait is not the nav's).
      j["detection_delay_s"] = std::round(1e3 * (f.detected_at_s - f.effective_at_s)) / 1e3;
      j["detected_by"] = f.detected_by;
    }
    list.push_back(j);
  }
  return list;
}

nlohmann::json SummaryJson(const Scenario& scenario, const TrialResult& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["scenario_file"] = scenario.path;
  j["seed"] = r.seed;
  j["state_hash"] = r.state_hash;
  j["sim_time_s"] = r.sim_time_s;
  j["ticks"] = r.ticks;
  j["outcome"] = r.outcome;
  j["outcome_reason"] = r.outcome_reason;
  j["home_error_m"] = std::round(r.home_error_m * 1e4) / 1e4;
  j["ending"] = r.ending.kind;
  if (r.ending.kind == "short") {
    j["ending_reason"] = r.ending.reason;
    j["short_decided_at_s"] = r.ending.decided_at_s;
    j["short_from_decision_m"] = r.ending.from_decision_m;
  }
  if (!r.faults.empty()) j["faults"] = FaultsJson(r.faults);
  j["gain_profile"] = scenario.gain_profile;
  for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it) j[it.key()] = it.value();
  if (r.camera_frames > 0) {
    j["camera_frames"] = r.camera_frames;
    j["camera_backend"] = r.camera_backend;
  }
  if (!r.video_path.empty()) j["video"] = std::filesystem::path(r.video_path).filename().string();
  return j;
}

void WriteFlightOutputs(const std::string& dir, const Scenario& scenario, const TrialResult& r) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create output folder: " + ec.message());

  {
    std::ofstream f(dir + "/summary.json");
    f << SummaryJson(scenario, r).dump(2) << "\n";
    if (!f) throw std::runtime_error(dir + "/summary.json: write failed");
  }
  {
    std::ofstream f(dir + "/events.jsonl");
    // The nav's events and the faults' starts, ends and detections, in time order (the
    // nav's first at the same time).
    std::vector<std::pair<double, nlohmann::json>> lines;
    for (const auto& e : r.events) {
      nlohmann::json j;
      j["t"] = msgs::ToSeconds(e.t);
      j["from"] = msgs::ToString(e.from);
      j["to"] = msgs::ToString(e.to);
      j["reason"] = e.reason;
      lines.emplace_back(msgs::ToSeconds(e.t), std::move(j));
    }
    for (const FaultEvent& e : r.fault_events) {
      lines.emplace_back(msgs::ToSeconds(e.t),
                         nlohmann::json{{"t", msgs::ToSeconds(e.t)}, {"fault", e.fault}, {"event", e.what}});
    }
    for (const FaultRecord& fr : r.faults) {
      if (fr.detected_at_s < 0.0) continue;
      lines.emplace_back(
          fr.detected_at_s,
          nlohmann::json{{"t", fr.detected_at_s}, {"fault", fr.name}, {"event", "detected"}, {"by", fr.detected_by}});
    }
    std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, j] : lines) f << j.dump() << "\n";
    nlohmann::json end;
    end["t"] = r.sim_time_s;
    end["outcome"] = r.outcome;
    end["reason"] = r.outcome_reason;
    end["ending"] = r.ending.kind;
    if (!r.ending.reason.empty()) end["ending_reason"] = r.ending.reason;
    f << end.dump() << "\n";
    if (!f) throw std::runtime_error(dir + "/events.jsonl: write failed");
  }
  WriteTrajectoryCsv(dir + "/trajectory.csv", r.trajectory);
  if (!r.vision_log.empty()) WriteVisionCsv(dir + "/vision.csv", r.vision_log);
  if (r.camera_frames > 0 || !r.timing.empty()) WriteTimingCsv(dir + "/timing.csv", r.timing);
  if (!r.pilot_rows.empty()) {
    // The synthetic pilot's sticks as a timeline: `pilot: {timeline: pilot.csv}` flies
    // them again, bit for bit.
    std::ofstream f(dir + "/pilot.csv");
    f << StickTimeline::Format(r.pilot_rows);
    if (!f) throw std::runtime_error(dir + "/pilot.csv: write failed");
  }
  PlotAnnotations notes;
  notes.title = "(" + r.scenario + ", seed " + std::to_string(r.seed) + ", " + r.outcome + ")";
  notes.home_W = r.home_W;
  notes.map_points_W = r.map_points_W;
  notes.jammer = scenario.jammer.enabled;
  notes.jammer_center_W = scenario.jammer.center_W;
  notes.jammer_radius_m = scenario.jammer.radius_m;
  WriteTrajectoryPlot(dir + "/trajectory.png", r.trajectory, notes);
}

}  // namespace boomerang::rig

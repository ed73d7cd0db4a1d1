#include "tools/trials/trial_record.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "rig/config/scenario_config.h"
#include "rig/flight_outputs.h"
#include "rig/trial.h"

namespace boomerang::tools::trials {

namespace {
// To `decimals` places, as the nearest double (which prints short).
double Round(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

nlohmann::ordered_json Point(const Eigen::Vector2d& p) { return {Round(p.x(), 2), Round(p.y(), 2)}; }

// The true track at 1 Hz (and the last row), world frame, cm.
nlohmann::ordered_json Track(const std::vector<rig::TrajectoryRow>& rows) {
  nlohmann::ordered_json track = nlohmann::ordered_json::array();
  double next_t = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].t + 1e-9 < next_t && i + 1 != rows.size()) continue;
    track.push_back(Point({rows[i].x, rows[i].y}));
    next_t = std::floor(rows[i].t + 1e-9) + 1.0;
  }
  return track;
}

// Where the fix was first lost in flight, world frame; none when it never was.
std::optional<Eigen::Vector2d> GpsLostPoint(const std::vector<rig::TrajectoryRow>& rows) {
  bool had_fix = false;
  for (const rig::TrajectoryRow& r : rows) {
    if (r.gps_ok) had_fix = true;
    if (had_fix && !r.gps_ok) return Eigen::Vector2d(r.x, r.y);
  }
  return std::nullopt;
}
}  // namespace

std::string ShellQuote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./=:,+") == std::string::npos;
  if (plain) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ReplayCommand(const TrialsRunId& run, const SampledTrial& trial, const std::string& program) {
  std::string cmd = program + " fly " + ShellQuote(run.scenario_path) + " --seed " + std::to_string(trial.seed);
  for (const std::string& o : run.overrides) cmd += " --set " + ShellQuote(o);
  for (const std::string& o : trial.overrides) cmd += " --set " + ShellQuote(o);
  char dir[32];
  std::snprintf(dir, sizeof dir, "replay/trial-%06d", trial.index);
  return cmd + " --out " + dir;
}

nlohmann::ordered_json RunTrialRecord(const TrialsRunId& run, const SampledTrial& trial, const TrialRecordOptions& o) {
  nlohmann::ordered_json line;
  line["trial"] = trial.index;
  line["seed"] = trial.seed;
  try {
    std::vector<std::string> overrides = run.overrides;
    overrides.insert(overrides.end(), trial.overrides.begin(), trial.overrides.end());
    const rig::Scenario scenario = rig::LoadScenario(run.scenario_path, overrides);
    rig::Trial sim(scenario, trial.seed);
    // The wall clock only decides whether to stop a runaway trial; it never enters the
    // simulated path. Checked every 4096 ticks (4 s of sim time at 1 kHz).
    const auto start = std::chrono::steady_clock::now();
    bool wall_timeout = false;
    for (std::int64_t n = 1; sim.Step(); ++n) {
      if (o.wall_timeout_s > 0.0 && n % 4096 == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > o.wall_timeout_s) {
        wall_timeout = true;
        break;
      }
    }
    const rig::TrialResult r = sim.Finish();
    nlohmann::json summary = rig::SummaryJson(scenario, r);
    // Machine-specific (which EGL backend drew the frames): not part of the result.
    summary.erase("camera_backend");
    summary.erase("scenario_file");
    line["outcome"] = wall_timeout ? std::string("wall_timeout") : r.outcome;
    line["outcome_reason"] =
        wall_timeout ? "stopped after " + ExactNumber(o.wall_timeout_s) + " s of wall time" : r.outcome_reason;
    line["success"] = !wall_timeout && r.outcome == "landed" && r.home_error_m <= scenario.success_radius_m;
    line["fly_away"] = r.ending.kind == "fly_away";
    line["home_error_m"] = summary["home_error_m"];
    line["state_hash"] = r.state_hash;
    for (auto it = summary.begin(); it != summary.end(); ++it) {
      if (!line.contains(it.key()) && it.key() != "outcome_reason") line[it.key()] = it.value();
    }
    // Time home against the straight line from where GPS was lost, at cruise speed.
    const double cruise = scenario.nav.gains.autopilot.max_speed_mps;
    if (summary.contains("gps_lost_at_m") && summary.contains("time_to_home_s") && cruise > 0.0) {
      const double straight_s = summary["gps_lost_at_m"].get<double>() / cruise;
      line["straight_line_time_s"] = Round(straight_s, 3);
      if (straight_s > 0.0) line["time_to_home_ratio"] = Round(summary["time_to_home_s"].get<double>() / straight_s, 4);
    }
    line["home_W"] = Point(r.home_W);
    if (!r.trajectory.empty()) line["end_W"] = Point({r.trajectory.back().x, r.trajectory.back().y});
    if (const auto lost = GpsLostPoint(r.trajectory)) line["gps_lost_W"] = Point(*lost);
    line["params"] = trial.values;
    line["replay"] = ReplayCommand(run, trial, o.program);
    line["track_W"] = Track(r.trajectory);
  } catch (const std::exception& e) {
    line["outcome"] = "error";
    line["outcome_reason"] = e.what();
    line["success"] = false;
    line["params"] = trial.values;
    line["replay"] = ReplayCommand(run, trial, o.program);
  }
  return line;
}

}  // namespace boomerang::tools::trials

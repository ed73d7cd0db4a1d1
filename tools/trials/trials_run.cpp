#include "tools/trials/trials_run.h"

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "rig/base/rng.h"
#include "rig/config/scenario_config.h"
#include "tools/trials/results_file.h"
#include "tools/trials/trials_config.h"
#include "tools/trials/trials_progress.h"
#include "tools/trials/trials_summary.h"
#if BOOMERANG_WITH_EGL
#include "tools/trials/trials_report.h"
#endif

namespace boomerang::tools::trials {

namespace fs = std::filesystem;

namespace {

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Mix64(HashName(text))));
  return buf;
}

nlohmann::ordered_json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw rig::ConfigError(path, 0, "", "missing: not the output folder of a trials run");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw rig::ConfigError(path, 0, "", std::string("not valid JSON: ") + e.what());
  }
}

void WriteJsonFile(const std::string& path, const nlohmann::ordered_json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << j.dump(2) << '\n';
    if (!out) throw std::runtime_error(tmp + ": write failed");
  }
  fs::rename(tmp, path);
}

// The keys two folders must agree on to hold trials of the same run.
void CheckSameRun(const nlohmann::ordered_json& expected, const nlohmann::ordered_json& found, const std::string& file,
                  bool same_part) {
  for (const char* key : {"scenario_hash", "overrides", "seed"}) {
    if (expected[key] != found[key]) {
      throw rig::ConfigError(
          file, 0, key, "belongs to another run (" + found[key].dump() + ", expected " + expected[key].dump() + ")");
    }
  }
  if (same_part && expected["part"] != found["part"]) {
    throw rig::ConfigError(file, 0, "part",
                           "was run as part " + found["part"].dump() + ", not " + expected["part"].dump());
  }
}

long PeakRssKib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

bool IsPartTrial(int i, const TrialsRunOptions& o) { return i % o.part_count == o.part_index; }

#if BOOMERANG_WITH_EGL
std::optional<Eigen::Vector2d> Xy(const nlohmann::ordered_json& l, const char* key) {
  if (!l.contains(key) || !l[key].is_array() || l[key].size() != 2) return std::nullopt;
  return Eigen::Vector2d(l[key][0].get<double>(), l[key][1].get<double>());
}

void WriteReport(const std::string& dir, const nlohmann::ordered_json& manifest,
                 const std::vector<nlohmann::ordered_json>& lines, const TrialsParams& params,
                 const rig::Scenario& base) {
  TrialsReportInput in;
  in.title = manifest["scenario_name"].get<std::string>() + ": " + std::to_string(lines.size()) + " trials, seed " +
             std::to_string(manifest["seed"].get<std::uint64_t>());
  in.success_radius_m = base.success_radius_m;
  in.parameter_name = params.report_parameter;
  for (const TrialVariable& v : params.vary) {
    if (in.parameter_name.empty() && !IsTextVariable(v.name)) in.parameter_name = v.name;
  }
  bool one_world = base.world.type == render::WorldParams::Type::kOrthophoto;
  for (const TrialVariable& v : params.vary) one_world = one_world && v.name != "world" && v.name != "world_seed";
  if (one_world) in.shared_world = base.world;
  for (const auto& l : lines) {
    TrialsReportTrial t;
    t.index = l["trial"].get<int>();
    t.outcome = l.value("outcome", std::string("?"));
    t.success = l.value("success", false);
    t.home_error_m =
        l.contains("home_error_m") && l["home_error_m"].is_number() ? l["home_error_m"].get<double>() : std::nan("");
    t.home_W = Xy(l, "home_W").value_or(Eigen::Vector2d::Zero());
    if (const auto end = Xy(l, "end_W")) t.landing_H = *end - t.home_W;
    if (const auto lost = Xy(l, "gps_lost_W")) t.gps_lost_H = *lost - t.home_W;
    if (!in.parameter_name.empty() && l.contains("params") && l["params"].contains(in.parameter_name)) {
      t.parameter = l["params"][in.parameter_name].get<double>();
    }
    if (l.contains("track_W")) {
      for (const auto& p : l["track_W"]) t.track_W.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    in.trials.push_back(std::move(t));
  }
  WriteTrialsReport(in, dir + "/report.png");
}
#endif

}  // namespace

nlohmann::ordered_json TrialsManifest(const TrialsRunOptions& o) {
  nlohmann::ordered_json m;
  m["scenario"] = o.run.scenario_path;
  m["scenario_name"] = fs::path(o.run.scenario_path).stem().string();
  // The scenario file's content (not the files it names): a resumed or merged run must
  // have been started from the same text.
  m["scenario_hash"] = FileHash(o.run.scenario_path);
  m["overrides"] = o.run.overrides;
  m["seed"] = o.run.seed;
  m["trials"] = o.trials;
  m["part"] = {o.part_index + 1, o.part_count};
  return m;
}

TrialsRunStats RunTrialsPart(const TrialsRunOptions& o, std::vector<nlohmann::ordered_json>* lines_out) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (o.trials < 1) throw rig::ConfigError("-n", 0, "n", "at least one trial");
  if (o.jobs < 1) throw rig::ConfigError("--jobs", 0, "jobs", "at least one job");
  if (o.part_count < 1 || o.part_index < 0 || o.part_index >= o.part_count) {
    throw rig::ConfigError("--shard", 0, "shard", "expected I/K with 1 <= I <= K");
  }
  // Everything that can be wrong with the input, before any trial runs.
  const rig::Scenario base = rig::LoadScenario(o.run.scenario_path, o.run.overrides);
  const TrialsParams params = LoadTrialsParams(o.run.scenario_path, o.run.overrides);
  const TrialSampler sampler(params, base);
  {
    const SampledTrial first = sampler.Sample(o.run.seed, 0);
    std::vector<std::string> all = o.run.overrides;
    all.insert(all.end(), first.overrides.begin(), first.overrides.end());
    rig::LoadScenario(o.run.scenario_path, all);
  }

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) throw std::runtime_error(o.out_dir + ": cannot create: " + ec.message());
  const std::string results_path = o.out_dir + "/results.jsonl";
  const std::string manifest_path = o.out_dir + "/trials.json";
  const nlohmann::ordered_json manifest = TrialsManifest(o);

  std::set<int> done;
  TrialsRunStats stats;
  if (fs::exists(results_path) && fs::file_size(results_path) > 0 && !o.resume) {  // never overwrite
    throw rig::ConfigError(results_path, 0, "--resume",
                           "holds trials already: pass --resume to run only the missing ones, or choose another --out");
  }
  const bool have_results = fs::exists(results_path) && fs::file_size(results_path) > 0;
  if (o.resume && (have_results || fs::exists(manifest_path))) {
    // ReadJsonFile refuses a folder with results but no trials.json: nobody knows whose they are.
    CheckSameRun(manifest, ReadJsonFile(manifest_path), manifest_path, true);
    const ResultsRead read = ReadResults(results_path, /*repair=*/true);
    for (const auto& l : read.lines) done.insert(l["trial"].get<int>());
    if (read.dropped_partial_tail && o.progress) {
      std::fprintf(stderr, "%s: dropped a cut-off last line (a killed run)\n", results_path.c_str());
    }
  }
  WriteJsonFile(manifest_path, manifest);

  std::vector<int> todo;
  for (int i = 0; i < o.trials; ++i) {
    if (!IsPartTrial(i, o)) continue;
    if (done.count(i)) {
      ++stats.kept;
    } else {
      todo.push_back(i);
    }
  }
  stats.to_run = static_cast<int>(todo.size());

  TrialRecordOptions record;
  record.wall_timeout_s = params.wall_timeout_s;
  record.program = o.program;
  {
    ResultsWriter writer(results_path);
    TrialsProgress progress(stats.to_run, o.progress_label, o.progress);
    std::atomic<std::size_t> next{0};
    std::atomic<int> failures{0};
    // A trial's own failures are in its line; what escapes (a results file that cannot be
    // written) stops every worker and is rethrown here.
    std::mutex error_mutex;
    std::exception_ptr error;
    const auto worker = [&] {
      try {
        for (std::size_t k = next++; k < todo.size(); k = next++) {
          const nlohmann::ordered_json line = RunTrialRecord(o.run, sampler.Sample(o.run.seed, todo[k]), record);
          writer.Append(line);
          const bool failed = !line.value("success", false);
          failures += failed ? 1 : 0;
          progress.TrialDone(failed);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = todo.size();
      }
    };
    std::vector<std::thread> threads;
    const int jobs = std::min<int>(o.jobs, std::max<int>(1, stats.to_run));
    for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    progress.Finish();
    stats.failures = failures;
  }

  // Every trial in the file, sorted (the summary takes those of this run's N and part);
  // a later line of a trial found twice loses.
  std::vector<nlohmann::ordered_json> lines;
  std::set<int> seen;
  for (auto& l : ReadResults(results_path, false).lines) {
    const int i = l["trial"].get<int>();
    if (seen.insert(i).second) lines.push_back(std::move(l));
  }
  SortByTrial(lines);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  stats.peak_rss_kib = PeakRssKib();
  if (lines_out) *lines_out = lines;
  WriteTrialsOutputs(o.out_dir, manifest, std::move(lines), &stats);
  return stats;
}

void WriteTrialsOutputs(const std::string& dir, const nlohmann::ordered_json& manifest,
                        std::vector<nlohmann::ordered_json> lines, const TrialsRunStats* stats) {
  SortByTrial(lines);
  WriteSortedResults(dir + "/results.jsonl", lines);
  const std::string scenario_path = manifest["scenario"].get<std::string>();
  const auto overrides = manifest["overrides"].get<std::vector<std::string>>();
  // Read (and so checked) whether or not a report is drawn.
  [[maybe_unused]] const TrialsParams params = LoadTrialsParams(scenario_path, overrides);
  const int n = manifest["trials"].get<int>();
  const int part = manifest["part"][0].get<int>() - 1, parts = manifest["part"][1].get<int>();
  const rig::Scenario base = rig::LoadScenario(scenario_path, overrides);
  TrialsSummaryInfo info;
  info.scenario = manifest["scenario_name"].get<std::string>();
  info.success_radius_m = base.success_radius_m;
  info.seed = manifest["seed"].get<std::uint64_t>();
  info.trials_requested = n;
  std::vector<nlohmann::ordered_json> run_lines;  // this run's N and part
  std::set<int> have;
  for (const auto& l : lines) {
    const int i = l["trial"].get<int>();
    if (i < n && i % parts == part && have.insert(i).second) run_lines.push_back(l);
  }
  lines = std::move(run_lines);
  for (int i = 0; i < n; ++i) {
    if (i % parts == part && !have.count(i)) info.missing.push_back(i);
  }
  WriteJsonFile(dir + "/summary.json", TrialsSummary(lines, info));
#if BOOMERANG_WITH_EGL
  WriteReport(dir, manifest, lines, params, base);
#endif
  if (stats) {
    nlohmann::ordered_json run;
    run["trials_run"] = stats->to_run;
    run["trials_kept"] = stats->kept;
    run["failures"] = stats->failures;
    run["wall_s"] = stats->wall_s;
    run["trials_per_hour"] = stats->wall_s > 0 ? 3600.0 * stats->to_run / stats->wall_s : 0.0;
    run["peak_rss_kib"] = stats->peak_rss_kib;
    WriteJsonFile(dir + "/run.json", run);
  }
}

int MergeTrials(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw rig::ConfigError("trials-merge", 0, "DIR", "no folders to merge");
  nlohmann::ordered_json manifest;
  std::map<int, nlohmann::ordered_json> by_trial;
  for (const std::string& dir : dirs) {
    const std::string mpath = dir + "/trials.json";
    const nlohmann::ordered_json m = ReadJsonFile(mpath);
    if (manifest.is_null()) {
      manifest = m;
    } else {
      CheckSameRun(manifest, m, mpath, false);
      if (m["trials"] != manifest["trials"]) throw rig::ConfigError(mpath, 0, "trials", "another N than " + dirs[0]);
    }
    const std::string rpath = dir + "/results.jsonl";
    for (auto& l : ReadResults(rpath, false).lines) {
      const int i = l["trial"].get<int>();
      auto [it, inserted] = by_trial.emplace(i, l);
      if (!inserted && it->second != l) {
        throw rig::ConfigError(rpath, 0, "trial",
                               "trial " + std::to_string(i) + " differs from the same trial in another folder");
      }
    }
  }
  manifest["part"] = {1, 1};
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create: " + ec.message());
  WriteJsonFile(out_dir + "/trials.json", manifest);
  std::vector<nlohmann::ordered_json> lines;
  for (auto& [i, l] : by_trial) lines.push_back(std::move(l));
  const int n = manifest["trials"].get<int>();
  int present = 0;
  for (const auto& [i, l] : by_trial) present += i < n ? 1 : 0;
  WriteTrialsOutputs(out_dir, manifest, std::move(lines), nullptr);
  return n - present;
}

}  // namespace boomerang::tools::trials

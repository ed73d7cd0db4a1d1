#include "tools/bench_trials.h"

#include <filesystem>
#include <stdexcept>
#include <thread>

#include "render/egl_context.h"
#include "rig/trials/trials_run.h"

namespace boomerang::tools {

nlohmann::ordered_json RunBenchTrials(const BenchTrialsOptions& o) {
  namespace fs = std::filesystem;
  // Fair to both: one rasteriser thread per job, so 2 jobs use 2 cores and 1 job uses 1.
  if (!render::SetSoftwareRasterizerThreads(1)) throw std::runtime_error("bench trials: EGL already initialised");
  std::string tmpl = (fs::temp_directory_path() / "boomerang-bench-trials-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("bench trials: cannot create a temporary folder");
  const fs::path tmp = tmpl;

  nlohmann::ordered_json out;
  out["benchmark"] = "trials";
  out["scenario"] = o.scenario;
  out["trials"] = o.trials;
  out["hardware_threads"] = std::thread::hardware_concurrency();
  std::vector<nlohmann::ordered_json> results[2];
  double rate[2] = {0, 0};
  for (int jobs = 1; jobs <= 2; ++jobs) {
    rig::TrialsRunOptions run;
    run.run.scenario_path = o.scenario;
    run.run.seed = o.seed;
    run.trials = o.trials;
    run.jobs = jobs;
    run.out_dir = (tmp / ("jobs" + std::to_string(jobs))).string();
    run.progress = false;
    const rig::TrialsRunStats stats = rig::RunTrialsPart(run, &results[jobs - 1]);
    rate[jobs - 1] = 3600.0 * stats.to_run / stats.wall_s;
    nlohmann::ordered_json r;
    r["jobs"] = jobs;
    r["wall_s"] = stats.wall_s;
    r["trials_per_hour"] = rate[jobs - 1];
    r["failures"] = stats.failures;
    out["runs"].push_back(r);
  }
  out["trials_per_hour_1_job"] = rate[0];
  out["trials_per_hour_2_jobs"] = rate[1];
  out["speedup"] = rate[1] / rate[0];
  out["scaling_efficiency"] = rate[1] / (2.0 * rate[0]);
  out["identical_results"] = results[0] == results[1];
  out["target"] = {{"scaling_efficiency_min", 0.9}};
  fs::remove_all(tmp);
  return out;
}

}  // namespace boomerang::tools

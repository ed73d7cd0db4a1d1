#include "tools/bench_trials.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tools/trials/trials_run.h"

extern char** environ;

namespace boomerang::tools {

namespace {
namespace fs = std::filesystem;

// Starts `boomerang trials ...` (this executable) with LP_NUM_THREADS=0: each job
// rasterises on its own thread, one rasteriser thread per job in every measurement.
pid_t StartTrials(const std::vector<std::string>& args) {
  std::vector<std::string> env_text = {"LP_NUM_THREADS=0"};
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("LP_NUM_THREADS=", 0) != 0) env_text.emplace_back(*e);
  }
  std::vector<char*> argv, envp;
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0) {
    throw std::runtime_error("bench trials: cannot start " + exe);
  }
  return pid;
}

void Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("bench trials: a trials run failed");
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

nlohmann::ordered_json RunBenchTrials(const BenchTrialsOptions& o) {
  std::string tmpl = (fs::temp_directory_path() / "boomerang-bench-trials-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("bench trials: cannot create a temporary folder");
  const fs::path tmp = tmpl;
  const std::vector<std::string> common = {
      "trials", o.scenario, "-n", std::to_string(o.trials), "--seed", std::to_string(o.seed), "--quiet"};

  // Each measurement: `trials` processes started together, timed until the last ends.
  struct Case {
    std::string name;
    std::vector<std::vector<std::string>> processes;
  };
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::vector<Case> cases = {
      {"1_job", {with({"--jobs", "1", "--out", (tmp / "j1").string()})}},
      {"2_jobs", {with({"--jobs", "2", "--out", (tmp / "j2").string()})}},
      {"2_processes",
       {with({"--shard", "1/2", "--out", (tmp / "p1").string()}),
        with({"--shard", "2/2", "--out", (tmp / "p2").string()})}},
  };
  nlohmann::ordered_json out;
  out["benchmark"] = "trials";
  out["scenario"] = o.scenario;
  out["trials"] = o.trials;
  out["hardware_threads"] = std::thread::hardware_concurrency();
  std::vector<double> rate;
  for (const Case& c : cases) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<pid_t> pids;
    for (const auto& args : c.processes) pids.push_back(StartTrials(args));
    for (pid_t pid : pids) Wait(pid);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rate.push_back(3600.0 * o.trials / wall);
    out["runs"].push_back(
        {{"case", c.name}, {"processes", c.processes.size()}, {"wall_s", wall}, {"trials_per_hour", rate.back()}});
  }
  trials::MergeTrials({(tmp / "p1").string(), (tmp / "p2").string()}, (tmp / "pm").string());
  out["trials_per_hour_1_job"] = rate[0];
  out["trials_per_hour_2_jobs"] = rate[1];
  out["scaling_efficiency"] = rate[1] / (2.0 * rate[0]);
  // The same two cores as two processes (shards): what the threads lose to sharing one process.
  out["trials_per_hour_2_processes"] = rate[2];
  out["scaling_efficiency_2_processes"] = rate[2] / (2.0 * rate[0]);
  const std::string r1 = ReadFile(tmp / "j1/results.jsonl");
  out["identical_results"] =
      !r1.empty() && r1 == ReadFile(tmp / "j2/results.jsonl") && r1 == ReadFile(tmp / "pm/results.jsonl");
  out["target"] = {{"scaling_efficiency_min", 0.9}};
  fs::remove_all(tmp);
  return out;
}

}  // namespace boomerang::tools

#include "tools/trials_command.h"

#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "render/egl_context.h"
#include "rig/config/config_node.h"
#include "tools/trials/trials_run.h"
#include "tools/trials_mpi.h"

namespace boomerang::tools {

namespace {
// "I/K" -> (I - 1, K).
std::pair<int, int> ParseShard(const std::string& text) {
  int i = 0, k = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &k, &tail) != 2 || k < 1 || i < 1 || i > k) {
    throw rig::ConfigError("--shard", 0, "shard", "expected I/K with 1 <= I <= K, got '" + text + "'");
  }
  return {i - 1, k};
}
}  // namespace

int RunTrialsCommand(const TrialsOptions& o, const std::string& program) {
  // llvmpipe rasterises on each job's own thread (LP_NUM_THREADS=0): the jobs are the
  // parallelism. Its worker threads belong to the process, not to a context, so with
  // LP_NUM_THREADS=1 every job's frames queue for one shared thread (2 jobs: efficiency
  // 0.74 against 0.96). Set before EGL starts; LP_NUM_THREADS in the environment wins.
  if (std::getenv("LP_NUM_THREADS") == nullptr) render::SetSoftwareRasterizerThreads(0);
  trials::TrialsRunOptions run;
  run.run.scenario_path = o.scenario;
  run.run.overrides = o.overrides;
  run.run.seed = o.seed;
  run.trials = o.n;
  run.jobs = o.jobs;
  run.out_dir = o.out_dir;
  run.resume = o.resume;
  run.program = program;
  run.progress = !o.quiet;
  if (!o.shard.empty()) std::tie(run.part_index, run.part_count) = ParseShard(o.shard);

  if (MpiWorld::Active()) {
    if (!o.shard.empty()) throw rig::ConfigError("--shard", 0, "shard", "use either mpirun or --shard, not both");
    return RunTrialsMpi(run);
  }
  const trials::TrialsRunStats stats = trials::RunTrialsPart(run);
  if (!o.quiet) {
    std::fprintf(stderr, "%d trials run (%d kept from before), %d failed, %.1f s; %s/summary.json\n", stats.to_run,
                 stats.kept, stats.failures, stats.wall_s, o.out_dir.c_str());
  }
  return 0;
}

int RunTrialsMerge(const std::vector<std::string>& dirs, const std::string& out_dir) {
  const int missing = trials::MergeTrials(dirs, out_dir);
  if (missing > 0) std::fprintf(stderr, "trials-merge: %d trials missing from the parts (see summary.json)\n", missing);
  return 0;
}

}  // namespace boomerang::tools

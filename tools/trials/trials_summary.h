#pragma once
// DIR/summary.json of a Monte Carlo run, from its results lines: the success rate within
// the success radius with its Wilson 95 % interval, CEP50 / R95 / maximum of home_error_m,
// fly-aways, crashes and other failures, time home against the straight line at cruise
// speed, the localisation RMSE distribution, and the worst trials with their replay
// commands. A pure function of the lines (sorted by trial first), so the same trials give
// the same summary however they were run.
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "tools/trials/quantile.h"
#include "tools/trials/trials_params.h"

namespace boomerang::tools::trials {

// Wilson score interval for k successes in n trials at normal quantile z (1.96 for 95 %).
// n = 0 gives [0, 1].
std::pair<double, double> WilsonInterval(int k, int n, double z = 1.959963984540054);

struct TrialsSummaryInfo {
  std::string scenario;
  std::uint64_t seed = 1;
  int trials_requested = 0;       // N of the run (all shards together)
  std::vector<int> missing;       // trial numbers < N with no line (a partial run or merge)
  double success_radius_m = 5.0;  // the scenario's
};

nlohmann::ordered_json TrialsSummary(std::vector<nlohmann::ordered_json> lines, const TrialsSummaryInfo& info,
                                     int worst_count = 10);

}  // namespace boomerang::tools::trials

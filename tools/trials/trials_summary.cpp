#include "tools/trials/trials_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "tools/trials/results_file.h"

namespace boomerang::tools::trials {

std::pair<double, double> WilsonInterval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {
// To `decimals` places, as the nearest double (which prints short).
double Round(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::isfinite(v) ? std::round(v * scale) / scale : v;
}

// count, mean, median, p95, max of a metric over the lines that have it; null when none do.
nlohmann::ordered_json Distribution(const std::vector<nlohmann::ordered_json>& lines, const char* key, int decimals) {
  std::vector<double> v;
  for (const auto& l : lines) {
    if (l.contains(key) && l[key].is_number()) v.push_back(l[key].get<double>());
  }
  nlohmann::ordered_json d;
  d["count"] = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  d["mean"] = Round(sum / v.size(), decimals);
  d["median"] = Round(Quantile(v, 0.5), decimals);
  d["p95"] = Round(Quantile(v, 0.95), decimals);
  d["max"] = Round(v.back(), decimals);
  return d;
}

bool Failed(const nlohmann::ordered_json& l) { return !l.value("success", false); }
double HomeError(const nlohmann::ordered_json& l) {
  return l.contains("home_error_m") && l["home_error_m"].is_number() ? l["home_error_m"].get<double>()
                                                                     : std::numeric_limits<double>::infinity();
}
}  // namespace

nlohmann::ordered_json TrialsSummary(std::vector<nlohmann::ordered_json> lines, const TrialsSummaryInfo& info,
                                     int worst_count) {
  SortByTrial(lines);
  const int n = static_cast<int>(lines.size());
  int successes = 0, fly_aways = 0;
  std::map<std::string, int> outcomes, endings, short_reasons;
  std::vector<double> errors;
  for (const auto& l : lines) {
    successes += l.value("success", false) ? 1 : 0;
    fly_aways += l.value("fly_away", false) ? 1 : 0;
    ++outcomes[l.value("outcome", std::string("?"))];
    if (l.contains("ending")) ++endings[l["ending"].get<std::string>()];
    if (l.contains("ending_reason")) ++short_reasons[l["ending_reason"].get<std::string>()];
    const double e = HomeError(l);
    if (std::isfinite(e)) errors.push_back(e);
  }
  std::sort(errors.begin(), errors.end());

  nlohmann::ordered_json s;
  s["scenario"] = info.scenario;
  s["seed"] = info.seed;
  s["trials_requested"] = info.trials_requested;
  s["trials"] = n;
  s["missing_trials"] = info.missing;
  s["success_radius_m"] = info.success_radius_m;
  s["successes"] = successes;
  s["success_rate"] = n > 0 ? Round(static_cast<double>(successes) / n, 6) : 0.0;
  const auto [lo, hi] = WilsonInterval(successes, n);
  s["success_rate_wilson95"] = {Round(lo, 6), Round(hi, 6)};
  nlohmann::ordered_json home;
  home["count"] = errors.size();
  home["cep50_m"] = Round(Quantile(errors, 0.5), 4);
  home["r95_m"] = Round(Quantile(errors, 0.95), 4);
  home["max_m"] = errors.empty() ? std::numeric_limits<double>::quiet_NaN() : errors.back();
  s["home_error"] = home;
  s["fly_aways"] = fly_aways;
  s["endings"] = endings;
  s["short_reasons"] = short_reasons;
  s["crashes"] = outcomes["crashed"];
  s["outcomes"] = outcomes;
  s["time_to_home_ratio"] = Distribution(lines, "time_to_home_ratio", 4);
  s["time_to_home_s"] = Distribution(lines, "time_to_home_s", 3);
  s["loc_rmse_m"] = Distribution(lines, "loc_rmse_m", 4);
  s["loc_max_error_m"] = Distribution(lines, "loc_max_error_m", 4);
  s["fix_rate"] = Distribution(lines, "fix_rate", 4);
  // The timing (timing.md): zero drops and latency with the ideal profile.
  s["frame_drop_rate"] = Distribution(lines, "frame_drop_rate", 4);
  s["vision_latency_median_ms"] = Distribution(lines, "vision_latency_median_ms", 3);
  s["vision_latency_p95_ms"] = Distribution(lines, "vision_latency_p95_ms", 3);
  s["link_loss_rate"] = Distribution(lines, "link_loss_rate", 5);

  // The worst: failures first, then by home error (a trial with none counts as worst).
  std::vector<const nlohmann::ordered_json*> order;
  for (const auto& l : lines) order.push_back(&l);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    if (Failed(*a) != Failed(*b)) return Failed(*a);
    return HomeError(*a) > HomeError(*b);
  });
  nlohmann::ordered_json worst = nlohmann::ordered_json::array();
  for (int i = 0; i < std::min<int>(worst_count, static_cast<int>(order.size())); ++i) {
    const auto& l = *order[i];
    nlohmann::ordered_json w;
    w["trial"] = l["trial"];
    w["seed"] = l["seed"];
    w["outcome"] = l.value("outcome", std::string("?"));
    w["outcome_reason"] = l.value("outcome_reason", std::string());
    w["home_error_m"] = l.contains("home_error_m") ? l["home_error_m"] : nlohmann::ordered_json();
    w["loc_rmse_m"] = l.contains("loc_rmse_m") ? l["loc_rmse_m"] : nlohmann::ordered_json();
    w["params"] = l.contains("params") ? l["params"] : nlohmann::ordered_json::object();
    w["replay"] = l.value("replay", std::string());
    worst.push_back(w);
  }
  s["worst"] = worst;
  return s;
}

}  // namespace boomerang::tools::trials

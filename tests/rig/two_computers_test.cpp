// The two-computer timing (rig/two_computers.h): the flight controller's command-loss
// failsafe with the link cut mid-flight, and what the timing telemetry reports.
#include "rig/two_computers.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "rig/config/scenario_config.h"
#include "rig/trial.h"

using namespace boomerang;

namespace {
std::string SourcePath(const std::string& rel) { return std::string(BOOMERANG_SOURCE_DIR) + "/" + rel; }

// The hover scenario on two computers (pc timing), its link cut from 20 s for 9 s.
rig::Scenario CutLinkHover() {
  return rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"),
                           {"timing.profile=pc", "link.outage.start_s=20", "link.outage.duration_s=9"});
}

const rig::TrajectoryRow& RowAt(const std::vector<rig::TrajectoryRow>& rows, double t) {
  for (const rig::TrajectoryRow& r : rows) {
    if (r.t >= t) return r;
  }
  return rows.back();
}
}  // namespace

TEST_CASE("Link cut mid-flight: the FC levels, holds, descends, and the restored link restores control",
          "[two_computers][failsafe]") {
  const rig::Scenario s = CutLinkHover();
  REQUIRE(s.timing.two_computers());
  const rig::TrialResult r = rig::Trial(s, 1).Run();
  const std::vector<rig::TrajectoryRow>& rows = r.trajectory;
  const nlohmann::json& fs = r.metrics.at("fc_failsafe");
  INFO("outcome " << r.outcome << " (" << r.outcome_reason << "), failsafe " << fs.dump());

  // The FC took over once, 0.5 s (command_timeout_s) after the cut, and gave control
  // back when commands came again at 29 s.
  CHECK(fs.at("engagements") == 1);
  CHECK(fs.at("first_at_s").get<double>() == Approx(20.5).margin(0.02));
  CHECK(fs.at("last_restored_at_s").get<double>() == Approx(29.0).margin(0.05));
  CHECK(fs.at("state_at_end") == "nominal");

  const double z_cut = RowAt(rows, 20.5).z;
  CHECK(z_cut == Approx(RowAt(rows, 19.0).z).margin(0.5));  // it was hovering
  // Hold (5 s): level, at the height it had.
  for (double t = 21.5; t <= 25.4; t += 0.1) {
    const rig::TrajectoryRow& row = RowAt(rows, t);
    INFO("t " << t << " z " << row.z << " roll " << row.roll << " pitch " << row.pitch);
    CHECK(std::abs(row.roll) < 4.0 * M_PI / 180.0);
    CHECK(std::abs(row.pitch) < 4.0 * M_PI / 180.0);
    CHECK(std::abs(row.z - z_cut) < 0.6);
  }
  // Then down at descent_speed_mps (0.5 m/s) until the link comes back: 1.75 m by 29 s.
  const double descent = RowAt(rows, 25.5).z - RowAt(rows, 29.0).z;
  CHECK(descent > 1.0);
  CHECK(descent < 2.5);
  for (double t = 26.5; t <= 29.0; t += 0.5) CHECK(RowAt(rows, t).vz < -0.2);
  // Control is back: the companion climbs it again to its 10 m hover, then lands it home.
  CHECK(RowAt(rows, 36.0).z - RowAt(rows, 0.0).z == Approx(10.0).margin(0.7));
  CHECK(r.outcome == "landed");
  CHECK(r.home_error_m < 2.0);
}

TEST_CASE("Two computers: a timing row for every link message, all delivered on a clean link",
          "[two_computers][timing]") {
  const rig::Scenario s =
      rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"), {"timing.profile=pc", "duration_s=10"});
  const rig::TrialResult r = rig::Trial(s, 1).Run();
  std::int64_t control = 0, baro = 0;
  for (const rig::TimingRow& row : r.timing) {
    REQUIRE(row.kind == rig::TimingKind::kLink);
    CHECK(row.t_end > row.t_start);
    CHECK(row.t_start >= row.t_capture);
    if (std::string(row.topic) == "/drone/control") ++control;
    if (std::string(row.topic) == "/drone/barometer") ++baro;
  }
  // The autopilot's 100 Hz and the barometer's 50 Hz over 10 s.
  CHECK(control == 1000);
  CHECK(baro == 500);
  CHECK(r.metrics.at("link_loss_rate") == 0.0);
  const nlohmann::json& down = r.metrics.at("link").at("fc_to_companion");
  CHECK(down.at("delivered") == down.at("sent"));
}

TEST_CASE("The link budget lists the topics that cross, at their rates, and each way fits half of 115200 baud",
          "[two_computers][link]") {
  const rig::Scenario s = rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"),
                                            {"timing.profile=pc", "duration_s=10", "link.baud=115200"});
  const rig::TrialResult r = rig::Trial(s, 1).Run();
  std::map<std::string, int> sent;
  for (const rig::TimingRow& row : r.timing) ++sent[row.topic];
  const std::vector<link::LinkBudgetEntry> budget = rig::CrossingTopics(s);
  CHECK(budget.size() == sent.size());
  std::map<std::string, double> share;
  for (const link::LinkBudgetRow& row : link::LinkBudget(s.link, budget)) {
    INFO(row.topic);
    CHECK(sent[row.topic] == Approx(row.rate_hz * 10.0).margin(1.0));
    share[row.direction] += row.share;
  }
  CHECK(share.at(link::kFcToCompanion) < 0.5);
  CHECK(share.at(link::kCompanionToFc) < 0.5);
  // rosserial_arduino's default 57600 baud does not leave half for the 100 Hz command.
  const rig::Scenario slow = rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"), {"link.baud=57600"});
  double up = 0.0;
  for (const link::LinkBudgetRow& row : link::LinkBudget(slow.link, rig::CrossingTopics(slow))) {
    if (row.direction == link::kCompanionToFc) up += row.share;
  }
  CHECK(up > 0.5);
}

TEST_CASE("The shipped compute profiles: jetson_tx2 is the measured pc times five, plus its camera latency",
          "[two_computers][compute]") {
  const rig::ComputeProfile pc =
      rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"), {"timing.profile=pc"}).timing.compute;
  const rig::ComputeProfile tx2 =
      rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"), {"timing.profile=jetson_tx2"}).timing.compute;
  CHECK(pc.name == "pc");
  CHECK(tx2.name == "jetson_tx2");
  CHECK(tx2.receive_s == Approx(5 * pc.receive_s));
  CHECK(tx2.prepare_per_mpix_s == Approx(5 * pc.prepare_per_mpix_s));
  CHECK(tx2.detect_per_mpix_s == Approx(5 * pc.detect_per_mpix_s));
  CHECK(tx2.project_per_keypoint_s == Approx(5 * pc.project_per_keypoint_s));
  CHECK(tx2.match_per_comparison_s == Approx(5 * pc.match_per_comparison_s));
  CHECK(tx2.ransac_per_match_s == Approx(5 * pc.ransac_per_match_s));
  CHECK(tx2.odometry_per_feature_s == Approx(5 * pc.odometry_per_feature_s));
  CHECK(tx2.fusion_s == Approx(5 * pc.fusion_s));
  CHECK(tx2.camera_latency_s > pc.camera_latency_s);
  // A key of the scenario goes on top of the profile file's.
  const rig::Scenario s = rig::LoadScenario(SourcePath("data/scenarios/hover.yaml"),
                                            {"timing.profile=jetson_tx2", "timing.compute.camera_latency_s=0.2"});
  CHECK(s.timing.compute.camera_latency_s == 0.2);
  CHECK(s.timing.compute.detect_per_mpix_s == tx2.detect_per_mpix_s);
}

TEST_CASE("A frame that arrives while the companion is busy is dropped, a result is fused when it ends",
          "[two_computers][compute]") {
  // A companion 40 times slower than the TX2: about 0.9 s a localising frame at 10 Hz.
  const rig::Scenario s = rig::LoadScenario(SourcePath("data/scenarios/return_home_generated.yaml"),
                                            {"timing.profile=jetson_tx2", "timing.compute_scale=40", "duration_s=150"});
  rig::TrialOptions o;
  o.record_trajectory = false;
  const rig::TrialResult r = rig::Trial(s, 1, o).Run();
  std::int64_t frames = 0, dropped = 0, processed = 0;
  for (const rig::TimingRow& row : r.timing) {
    if (row.kind != rig::TimingKind::kFrame) continue;
    ++frames;
    if (row.dropped) {
      ++dropped;
      CHECK(std::string(row.reason) == "busy");
      continue;
    }
    // Processing starts when the frame is in memory (the camera latency after capture).
    CHECK(row.t_start - row.t_capture == msgs::FromSeconds(s.timing.compute.camera_latency_s));
    CHECK(row.t_end > row.t_start);
    if (row.processed) ++processed;
  }
  INFO("frames " << frames << ", dropped " << dropped << ", processed " << processed);
  CHECK(dropped > 0);
  CHECK(r.metrics.at("frame_drop_rate").get<double>() == Approx(static_cast<double>(dropped) / frames).margin(1e-4));
  CHECK(r.metrics.at("vision_latency_p95_ms").get<double>() > 500.0);
}

TEST_CASE(
    "Two computers: the link's faults: off is a cut the FC's failsafe meets, intermittent and delay act "
    "per message",
    "[two_computers][faults]") {
  const std::string hover = SourcePath("data/scenarios/hover.yaml");
  // The link's off fault for 9 s from 20 s: the same cut as link.outage, the same failsafe.
  const rig::Scenario off = rig::LoadScenario(
      hover, {"timing.profile=pc", "faults=[{component: link, type: off, start_s: 20, duration_s: 9}]"});
  const rig::TrialResult r = rig::Trial(off, 1).Run();
  const nlohmann::json& fs = r.metrics.at("fc_failsafe");
  INFO("outcome " << r.outcome << ", failsafe " << fs.dump() << ", link " << r.metrics.at("link").dump());
  CHECK(fs.at("engagements") == 1);
  CHECK(fs.at("first_at_s").get<double>() == Approx(20.5).margin(0.02));
  CHECK(fs.at("last_restored_at_s").get<double>() == Approx(29.0).margin(0.05));
  CHECK(r.metrics.at("link").at("fault_dropped").get<std::int64_t>() > 100);
  REQUIRE(r.faults.size() == 1);
  CHECK(r.faults[0].name == "link.off");
  CHECK(r.faults[0].end_s == Approx(29.0).margin(0.01));
  CHECK(r.faults[0].detected_at_s > 20.0);  // the companion hears nothing from the FC: its sensors go silent
  CHECK(r.outcome == "landed");
  CHECK(r.home_error_m < 2.0);

  // Off for good: the FC holds, descends and lands on its own; the companion, cut off,
  // never hears of it, and the flight still ends there, landed (not a timeout).
  const rig::Scenario cut =
      rig::LoadScenario(hover, {"timing.profile=pc", "faults=[{component: link, type: off, start_s: 20}]"});
  const rig::TrialResult c = rig::Trial(cut, 1).Run();
  INFO("cut for good: " << c.outcome << " (" << c.outcome_reason << ") at " << c.sim_time_s << " s");
  CHECK(c.outcome == "landed");
  CHECK(c.outcome_reason == "touchdown on the flight controller's failsafe, motors off");
  CHECK(c.sim_time_s < cut.duration_s);

  // A fifth of the messages lost from 20 s to the end; and a 0.2 s delay: neither engages
  // the failsafe (commands still come within its 0.5 s), both are counted or felt.
  const rig::Scenario lossy = rig::LoadScenario(
      hover, {"timing.profile=pc", "faults=[{component: link, type: intermittent, start_s: 20, severity: 0.2}]"});
  const rig::TrialResult l = rig::Trial(lossy, 1).Run();
  const std::int64_t dropped = l.metrics.at("link").at("fault_dropped").get<std::int64_t>();
  const std::int64_t sent = l.metrics.at("link").at("fc_to_companion").at("sent").get<std::int64_t>() +
                            l.metrics.at("link").at("companion_to_fc").at("sent").get<std::int64_t>();
  CHECK(dropped > 0);
  CHECK(l.metrics.at("fc_failsafe").at("engagements") == 0);
  CHECK(l.outcome == "landed");
  INFO("dropped " << dropped << " of " << (dropped + sent));
  const rig::Scenario slow = rig::LoadScenario(
      hover, {"timing.profile=pc", "faults=[{component: link, type: delay, start_s: 20, delay_s: 0.2}]"});
  const rig::TrialResult d = rig::Trial(slow, 1).Run();
  CHECK(d.metrics.at("link").at("fault_dropped").get<std::int64_t>() == 0);
  CHECK(d.state_hash != rig::Trial(rig::LoadScenario(hover, {"timing.profile=pc"}), 1).Run().state_hash);
  CHECK(d.outcome == "landed");
}

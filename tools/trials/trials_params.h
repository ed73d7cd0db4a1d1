#pragma once
// The `trials:` section of a scenario: what varies from one Monte Carlo trial to the next
// and how the run is judged. Plain data; tools/trials/trials_config.cpp reads it from YAML.
#include <string>
#include <vector>

namespace boomerang::tools::trials {

// One varied quantity: a uniform range [min, max] (integers for world_seed) or a list
// whose items are drawn with equal probability.
struct TrialVariable {
  enum class Kind { kRange, kList };
  std::string name;  // one of TrialVariableNames()
  Kind kind = Kind::kRange;
  double min = 0.0, max = 0.0;     // kRange
  std::vector<std::string> items;  // kList: the YAML scalars as written
};

struct TrialsParams {
  // In the fixed order of TrialVariableNames(), whatever the order in the file.
  std::vector<TrialVariable> vary;
  // (A trial succeeds when it lands within the scenario's success_radius_m of take-off;
  // it is a fly-away when its `ending` is: rig/ending.h.)
  // Where the jammer is placed by distance: the outbound leg goes this much beyond the
  // meeting point, so the drone meets the jammer before its last waypoint, m. >= 0.
  double route_beyond_jammer_m = 150.0;
  // A trial still running after this much wall time is stopped and recorded as
  // `wall_timeout`, s. 0: no limit. (Wall time is the one non-deterministic outcome.)
  double wall_timeout_s = 0.0;
  // The sampled variable report.png plots home_error_m against. Empty: the first varied
  // numeric one.
  std::string report_parameter;
};

// The names a `trials.vary` entry may take, in the order they are sampled and written:
//   wind_speed_mps, wind_direction_deg (from, compass), gust_w20_mps (Dryden W20),
//   jammer_distance_m (from home, where the jammer switches on), jammer_bearing_deg
//   (compass bearing of the outbound leg from home), cruise_altitude_m, route_rotation_deg
//   (clockwise about home), sensor_noise_scale, sensor_bias_scale, camera_focal_error
//   (fraction: the nav's focal length is (1 + e) times the true one), camera_cx_error_px,
//   camera_cy_error_px, brightness (exposure gain), contrast, world (world files), world_seed
//   (integer; generated worlds); with two computers (timing.profile pc or jetson_tx2):
//   compute_scale, link_baud (a list: a UART takes whole, achievable rates), link_loss_rate,
//   camera_latency_s; one injected fault (docs/faults.md; it replaces the scenario's
//   `faults`): fault (a list of component.type, e.g. gyro.bias), fault_motor (a motor
//   fault's motor: whole numbers), fault_axis (a list of all, x, y, z: a three-axis
//   sensor's), fault_start_s, fault_duration_s (unvaried: the fault lasts), fault_severity;
//   the synthetic pilot's (pilot.model.enabled; docs/pilot.md): pilot_path_length_m,
//   pilot_turniness, pilot_speed_mps, pilot_altitude_min_m, pilot_altitude_max_m (keep
//   the two altitude ranges apart: a trial whose minimum is above its maximum is an error).
const std::vector<std::string>& TrialVariableNames();
// The variables whose values are texts (world files, fault kinds, axes), not numbers.
bool IsTextVariable(const std::string& name);

}  // namespace boomerang::tools::trials

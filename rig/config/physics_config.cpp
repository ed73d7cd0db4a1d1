// YAML -> physics Params: airframe, motors, environment, jammer.
#include <cmath>

#include "rig/config/scenario_config.h"

namespace boomerang::rig {

namespace {
void BindMotor(ConfigNode& n, physics::MotorParams& p) {
  n.Get("max_rpm", p.max_rpm, Range::Positive());
  n.Get("idle_rpm", p.idle_rpm, Range::NonNegative());
  n.Get("time_constant_s", p.time_constant_s, Range::Between(0, 1));
  n.Get("thrust_coefficient_n_per_rpm2", p.thrust_coefficient_n_per_rpm2, Range::Positive());
  std::string model(physics::TorqueModelName(p.torque_model));
  n.GetChoice("torque_model", model, {"linear", "quadratic"});
  p.torque_model = *physics::TorqueModelFromName(model);
  n.Get("torque_coefficient_nm_per_rpm", p.torque_coefficient_nm_per_rpm, Range::NonNegative());
  n.Get("torque_coefficient_nm_per_rpm2", p.torque_coefficient_nm_per_rpm2, Range::NonNegative());
  if (p.idle_rpm >= p.max_rpm) n.Fail("idle_rpm", "must be below max_rpm");
  n.Finish();
}
}  // namespace

void BindAirframe(ConfigNode& n, physics::AirframeParams& p) {
  n.Skip("name");
  n.Skip("description");
  n.Get("mass_kg", p.mass_kg, Range::Positive());
  n.Get("inertia_kgm2", p.inertia_kgm2, Range::Positive());
  const auto& I = p.inertia_kgm2;
  for (int i = 0; i < 3; ++i) {
    if (I[i] > I[(i + 1) % 3] + I[(i + 2) % 3]) n.Fail("inertia_kgm2", "violates the triangle inequality");
  }
  n.Get("arm_length_m", p.arm_length_m, Range::Positive());
  n.Get("collision_box_m", p.collision_box_m, Range::Positive());
  std::string layout(physics::FrameLayoutName(p.layout));
  n.GetChoice("layout", layout, {"quad_x"});
  p.layout = *physics::FrameLayoutFromName(layout);
  ConfigNode motor = n.Child("motor");
  BindMotor(motor, p.motor);
  n.Get("linear_drag_n_per_mps", p.linear_drag_n_per_mps, Range::NonNegative());
  n.Get("drag_area_m2", p.drag_area_m2, Range::NonNegative());
  n.Get("drag_coefficient", p.drag_coefficient, Range::NonNegative());
  n.Get("contact_friction", p.contact_friction, Range::Between(0, 10));
  n.Get("crash_speed_mps", p.crash_speed_mps, Range::Positive());
  n.Get("crash_tilt_deg", p.crash_tilt_deg, Range::Between(1e-6, 180));
  n.Finish();
}

void BindEnvironment(ConfigNode& n, physics::EnvironmentParams& p) {
  n.Get("gravity_mps2", p.gravity_mps2, Range::Positive());
  n.Get("air_density_kgpm3", p.air_density_kgpm3, Range::Positive());
  n.Get("isa_density", p.isa_density);
  n.Get("ground_altitude_m", p.ground_altitude_m, Range::Between(-400, 11000));
  n.Get("ground_friction", p.ground_friction, Range::Between(0, 10));
  ConfigNode wind = n.Child("wind");
  wind.Get("speed_mps", p.wind.speed_mps, Range::Between(0, 40));
  wind.Get("direction_from_deg", p.wind.direction_from_deg, Range::Between(0, 360));
  wind.Finish();
  ConfigNode turb = n.Child("turbulence");
  turb.Get("enabled", p.turbulence.enabled);
  turb.Get("w20_mps", p.turbulence.w20_mps, Range::Between(0, 40));
  turb.Get("min_airspeed_mps", p.turbulence.min_airspeed_mps, Range::Positive());
  turb.Get("refresh_period_s", p.turbulence.refresh_period_s, Range::NonNegative());
  turb.Finish();
  n.Finish();
}

void BindJammer(ConfigNode& n, physics::JammerParams& p) {
  if (n.Has("center_m")) p.enabled = true;  // placing a jammer turns it on unless said otherwise
  n.Get("enabled", p.enabled);
  Eigen::Vector3d c = p.center_W;
  std::vector<double> center;
  n.Get("center_m", center);
  if (!center.empty()) {
    if (center.size() != 2 && center.size() != 3) n.Fail("center_m", "expected [x, y] or [x, y, z]");
    c = Eigen::Vector3d(center[0], center[1], center.size() == 3 ? center[2] : 0.0);
  }
  p.center_W = c;
  n.Get("radius_m", p.radius_m, Range::NonNegative());
  n.Get("start_time_s", p.start_time_s, Range::Between(0, 9e9));
  if (n.Has("end_time_s")) {
    const YAML::Node& v = n.yaml()["end_time_s"];
    if (v.IsScalar() && (v.Scalar() == ".inf" || v.Scalar() == "inf")) {
      n.Skip("end_time_s");
    } else {
      n.Get("end_time_s", p.end_time_s, Range::AtLeast(p.start_time_s));
    }
  }
  n.Get("switch_on_distance_m", p.switch_on_distance_m, Range::NonNegative());
  n.Get("jams_gps", p.jams_gps);
  n.Get("jams_rc", p.jams_rc);
  n.Finish();
}

void BindSpoofer(ConfigNode& n, physics::GpsSpooferParams& p) {
  p.enabled = n.Has("offset_m");  // giving an offset turns it on
  n.Get("enabled", p.enabled);
  std::vector<double> offset;
  n.Get("offset_m", offset);
  if (!offset.empty()) {
    if (offset.size() != 2) n.Fail("offset_m", "expected [east, north]");
    p.offset_m = Eigen::Vector2d(offset[0], offset[1]);
  }
  n.Get("start_time_s", p.start_time_s, Range::Between(0, 9e9));
  n.Get("ramp_s", p.ramp_s, Range::NonNegative());
  n.Finish();
}

}  // namespace boomerang::rig

#pragma once
// The airframe: mass properties, geometry, motors, drag and crash limits. Defaults are a
// DJI Phantom 4-class quad X (1.38 kg, 350 mm diagonal, 9.4x5 inch props); see
// docs/airframe.md for where each number comes from and which are estimates.
//
// Motor numbering and spin (fixed; the nav mixer depends on it), body FLU, PX4 quad X:
//   motor 0 front-right (+x, -y) CCW seen from above
//   motor 1 rear-left   (-x, +y) CCW
//   motor 2 front-left  (+x, +y) CW
//   motor 3 rear-right  (-x, -y) CW
// Each sits arm_length_m from the centre of mass along its 45 degree diagonal, in the
// plane z = 0. A CCW propeller pushes the body clockwise seen from above (torque -z).
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "physics/motor.h"
#include "rig/base/msgs/control.h"
#include "rig/base/params.h"

namespace boomerang::physics {

enum class FrameLayout {
  kQuadX,  // the order above
};

inline const EnumNames<FrameLayout> kFrameLayoutNames = {{"quad_x", FrameLayout::kQuadX}};
std::string_view FrameLayoutName(FrameLayout layout);  // "quad_x"
std::optional<FrameLayout> FrameLayoutFromName(std::string_view name);

struct AirframeParams {
  double mass_kg = 1.38;  // kg, take-off mass with battery and props; > 0
  // kg m^2, principal moments about the body x (forward), y (left), z (up) axes; > 0,
  // and each no larger than the sum of the other two (triangle inequality).
  Eigen::Vector3d inertia_kgm2{0.010, 0.011, 0.018};
  double arm_length_m = 0.175;  // m, centre of mass to motor axis (half the 350 mm diagonal); > 0
  // m, full edge lengths (x, y, z) of the collision box, centred on the centre of mass; > 0.
  Eigen::Vector3d collision_box_m{0.29, 0.29, 0.19};
  FrameLayout layout = FrameLayout::kQuadX;
  MotorParams motor;  // the same for all four motors

  // Drag on the air-relative velocity v_B (body axes):
  //   F_B = -(linear_drag .* v_B) - 0.5 rho Cd (drag_area .* v_B) |v_B|
  Eigen::Vector3d linear_drag_n_per_mps{0.18, 0.18, 0.18};  // N/(m/s), rotor (induced) drag; >= 0
  Eigen::Vector3d drag_area_m2{0.035, 0.035, 0.060};        // m^2, reference area per body axis; >= 0
  double drag_coefficient = 1.0;                            // Cd, dimensionless; >= 0

  double contact_friction = 0.8;  // landing gear friction coefficient (Bullet multiplies the ground's); [0, 10]
  double crash_speed_mps = 4.0;   // m/s, touching the ground faster than this (vertically) is a crash; > 0
  double crash_tilt_deg = 60.0;   // deg, tilting further than this while touching the ground is a crash; (0, 180]

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mass_kg", mass_kg, "kg", Range::Positive());
    a->Visit("inertia_kgm2", inertia_kgm2, "kg m^2", Range::Positive());
    const Eigen::Vector3d& I = inertia_kgm2;
    a->Check(I[0] <= I[1] + I[2] && I[1] <= I[2] + I[0] && I[2] <= I[0] + I[1], "inertia_kgm2",
             "each moment must be at most the sum of the other two (the triangle inequality)");
    a->Visit("arm_length_m", arm_length_m, "m", Range::Positive());
    a->Visit("collision_box_m", collision_box_m, "m", Range::Positive());
    a->Enum("layout", layout, kFrameLayoutNames);
    a->Section("motor", motor);
    a->Visit("linear_drag_n_per_mps", linear_drag_n_per_mps, "N/(m/s)", Range::NonNegative());
    a->Visit("drag_area_m2", drag_area_m2, "m^2", Range::NonNegative());
    a->Visit("drag_coefficient", drag_coefficient, "", Range::NonNegative());
    a->Visit("contact_friction", contact_friction, "", Range::Between(0, 10));
    a->Visit("crash_speed_mps", crash_speed_mps, "m/s", Range::Positive());
    a->Visit("crash_tilt_deg", crash_tilt_deg, "deg", Range::Above(0, 180));
  }
};

// Where a motor sits and which way it spins.
struct MotorMount {
  Eigen::Vector3d p_BM = Eigen::Vector3d::Zero();  // m, rotor hub in the body frame
  // +1: CCW seen from above (rotor angular velocity along +z_B), so the body feels
  // -ReactionTorque() about z_B; -1: CW, the body feels +ReactionTorque().
  int spin_direction = 1;
};

using MotorMounts = std::array<MotorMount, msgs::kMotorCount>;

// The four mounts in motor-index order (the convention above). Hand these to nav.
MotorMounts MotorMountsFor(const AirframeParams& airframe);

// Power (0..1) at which the four motors together carry the weight, and the ratio of
// full thrust to weight.
double HoverPower(const AirframeParams& airframe, double gravity_mps2);
double ThrustToWeight(const AirframeParams& airframe, double gravity_mps2);

}  // namespace boomerang::physics

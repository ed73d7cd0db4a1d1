#include "rig/pilot/pilot_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "nav/control/stick_shaping.h"
#include "rig/base/bad_input.h"

namespace boomerang::rig {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kTakeoffHeightM = 20.0;  // the altitude-mode part of the climb
constexpr double kHeightChangeRateMps = 1.5;
constexpr double kTailM = 100.0;     // room kept straight on after every leg
constexpr double kFlyOnS = 15.0;     // on along the last leg after the path's end
constexpr double kHandOverS = 30.0;  // the mode switch to auto, after the path's end
constexpr double kSampleS = 0.25;    // the rows' spacing
constexpr double kCheckStepM = 5.0;  // the area test's spacing along a candidate

double Wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// What the pilot means to do from t on (the sticks before lag and tremor).
struct Intent {
  double t = 0.0;
  double pitch = 0.0, yaw = 0.0, throttle = 0.0;
  msgs::ManualMode mode = msgs::ManualMode::kPosition;
};

// The vehicle as the plan flies it: horizontal position, heading (ENU), height.
struct Pose {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

// Forward at speed v with the heading turning at rate w (rad/s, + counter-clockwise) for
// duration s: where it gets to, exactly (an arc, or a straight when w = 0).
Pose Fly(const Pose& from, double v, double w, double s) {
  Pose to = from;
  if (w == 0.0) {
    to.p += v * s * Eigen::Vector2d(std::cos(from.heading), std::sin(from.heading));
  } else {
    const double r = v / w;
    to.heading = from.heading + w * s;
    to.p += r * Eigen::Vector2d(std::sin(to.heading) - std::sin(from.heading),
                                -std::cos(to.heading) + std::cos(from.heading));
  }
  return to;
}

bool Inside(const Eigen::Vector2d& p, const PilotModelParams& m) {
  return p.x() >= m.area_min_m.x() && p.y() >= m.area_min_m.y() && p.x() <= m.area_max_m.x() &&
         p.y() <= m.area_max_m.y();
}

// A piece of flight at speed v: `s` seconds turning at w.
struct Piece {
  double w = 0.0, s = 0.0;
};

// Whether flying the pieces from `from` (then kTailM straight on) stays in the area.
bool StaysInside(const Pose& from, double v, const std::vector<Piece>& pieces, const PilotModelParams& m) {
  Pose at = from;
  std::vector<Piece> all = pieces;
  all.push_back({0.0, kTailM / v});
  for (const Piece& piece : all) {
    const double dt = kCheckStepM / v;
    for (double s = 0.0; s < piece.s; s += dt) {
      if (!Inside(Fly(at, v, piece.w, s).p, m)) return false;
    }
    at = Fly(at, v, piece.w, piece.s);
    if (!Inside(at.p, m)) return false;
  }
  return true;
}
}  // namespace

PilotPlan PlanPilotFlight(const PilotModelParams& m, const nav::ManualControlParams& manual,
                          const Eigen::Vector2d& home_W, double home_yaw_rad, Rng rng) {
  if (!(m.area_max_m.x() > m.area_min_m.x() && m.area_max_m.y() > m.area_min_m.y())) {
    throw BadInput("pilot.model: area_min_m and area_max_m must give an area (x and y of the corners, world frame)");
  }
  if (!Inside(home_W, m)) throw BadInput("pilot.model: the take-off point is outside the area");
  if (m.speed_mps > manual.max_speed_mps) {
    throw BadInput("pilot.model.speed_mps = " + Range::Text(m.speed_mps) +
                   ": more than position mode's control.manual.max_speed_mps = " + Range::Text(manual.max_speed_mps));
  }
  const double yaw_rate = m.turn_rate_dps * kDegToRad;
  if (yaw_rate > manual.max_yaw_rate_radps) {
    throw BadInput("pilot.model.turn_rate_dps: more than the yaw stick gives (control.manual.max_yaw_rate_dps)");
  }
  const nav::StickShapingParams throttle_shape{manual.throttle_deadband, 0.0};
  const auto yaw_stick = [&](double w) {  // + counter-clockwise; the stick is clockwise positive
    return -nav::UnshapeStick(w / manual.max_yaw_rate_radps, manual.sticks);
  };
  const auto climb_stick = [&](double rate) {
    return nav::UnshapeStick(rate >= 0 ? rate / manual.max_climb_mps : rate / manual.max_descent_mps, throttle_shape);
  };

  PilotPlan plan;
  std::vector<Intent> intents;
  Pose pose{home_W, home_yaw_rad};
  double t = 0.0, z = 0.0;
  // The pilot means to hold these sticks from at_s on.
  const auto intend = [&](double at_s, double pitch, double yaw, double throttle,
                          msgs::ManualMode mode = msgs::ManualMode::kPosition) {
    intents.push_back({at_s, pitch, yaw, throttle, mode});
  };
  const auto track = [&](double v, double w, double s) {  // the planned track, a point a second
    for (double k = 1.0; k <= s; k += 1.0) plan.path_W.push_back(Fly(pose, v, w, k).p);
    pose = Fly(pose, v, w, s);
  };

  // The take-off.
  plan.path_W.push_back(pose.p);
  intend(t, 0, 0, 0, msgs::ManualMode::kAltitude);
  t = 2.0;
  intend(t, 0, 0, 1.0, msgs::ManualMode::kAltitude);
  t += kTakeoffHeightM / manual.max_climb_mps;
  intend(t, 0, 0, 0, msgs::ManualMode::kAltitude);
  t += 1.0;
  intend(t, 0, 0, 0);
  z = rng.Uniform(m.altitude_min_m, m.altitude_max_m);
  intend(t, 0, 0, 1.0);
  t += (z - kTakeoffHeightM) / manual.max_climb_mps;
  intend(t, 0, 0, 0);
  t += 1.0;

  double flown = 0.0, pitch = 0.0;
  while (flown < m.path_length_m) {
    const double v = rng.Uniform(0.6, 1.0) * m.speed_mps;
    const double length = std::min(rng.Uniform(m.leg_min_m, m.leg_max_m), m.path_length_m - flown);
    double turn = std::clamp(rng.Normal() * m.turniness * kPi / 2.0, -150.0 * kDegToRad, 150.0 * kDegToRad);
    // A turn of `turn` at the turn rate, then straight for the rest of the leg.
    const auto pieces = [&](double a) {
      const double turn_s = std::abs(a) / yaw_rate;
      const double straight_s = std::max(0.0, length / v - turn_s);
      return std::vector<Piece>{{std::copysign(yaw_rate, a), turn_s}, {0.0, straight_s}};
    };
    if (!StaysInside(pose, v, pieces(turn), m)) {
      // Back toward the middle of the area.
      const Eigen::Vector2d to_centre = 0.5 * (m.area_min_m + m.area_max_m) - pose.p;
      turn = Wrap(std::atan2(to_centre.y(), to_centre.x()) - pose.heading);
      if (!StaysInside(pose, v, pieces(turn), m)) {
        throw BadInput("pilot.model: the area is too small for the legs and their turns (a leg of " +
                       Range::Text(length) + " m and 100 m beyond it do not fit)");
      }
    }
    const std::vector<Piece> leg = pieces(turn);
    pitch = nav::UnshapeStick(v / manual.max_speed_mps, manual.sticks);
    if (leg[0].s > 0.0) {
      intend(t, pitch, yaw_stick(leg[0].w), 0.0);
      track(v, leg[0].w, leg[0].s);
      t += leg[0].s;
    }
    // The straight, with a height change now and then.
    double throttle = 0.0, change_s = 0.0;
    if (rng.Uniform01() < m.height_change_probability) {
      const double to = rng.Uniform(m.altitude_min_m, m.altitude_max_m);
      const double rate = std::copysign(kHeightChangeRateMps, to - z);
      change_s = std::min(std::abs(to - z) / kHeightChangeRateMps, leg[1].s);
      throttle = climb_stick(rate);
      z += rate * change_s;
    }
    intend(t, pitch, 0.0, throttle);
    if (change_s > 0.0 && change_s < leg[1].s) intend(t + change_s, pitch, 0.0, 0.0);
    track(v, 0.0, leg[1].s);
    t += leg[1].s;
    flown += v * (leg[0].s + leg[1].s);  // a turn longer than the drawn leg is flown whole
    // A loop now and then, where it fits.
    if (flown < m.path_length_m && rng.Uniform01() < 0.5 * m.turniness) {
      const double r = rng.Uniform(m.loop_radius_min_m, m.loop_radius_max_m);
      const double w = std::copysign(std::min(v / r, manual.max_yaw_rate_radps), rng.Uniform01() - 0.5);
      const double loop_s = 2.0 * kPi / std::abs(w);
      if (flown + v * loop_s <= m.path_length_m && StaysInside(pose, v, {{w, loop_s}}, m)) {
        intend(t, pitch, yaw_stick(w), 0.0);
        track(v, w, loop_s);
        t += loop_s;
        flown += v * loop_s;
        plan.loops += 1;
      }
    }
  }
  plan.path_end_s = t;
  // On along the last leg, then let go, then hand over.
  intend(t, pitch, 0.0, 0.0);
  t += kFlyOnS;
  intend(t, 0, 0, 0);
  const double end_s = plan.path_end_s + kHandOverS;

  // The human: each move late by the reaction lag, a tremor on roll and pitch, sampled.
  std::vector<double> moves(intents.size());
  for (std::size_t i = 0; i < intents.size(); ++i) {
    const double lag = m.reaction_lag_s * rng.Uniform(0.5, 1.5);
    moves[i] = std::max(i ? moves[i - 1] + kSampleS : 0.0, intents[i].t + (i ? lag : 0.0));
  }
  const double a = std::exp(-kSampleS / m.stick_noise_tau_s);
  const double kick = m.stick_noise * std::sqrt(1.0 - a * a);
  double roll_noise = 0.0, pitch_noise = 0.0;
  std::size_t active = 0;
  for (int k = 0; k * kSampleS <= end_s + 1e-9; ++k) {
    const double ts = k * kSampleS;
    while (active + 1 < intents.size() && moves[active + 1] <= ts) ++active;
    const Intent& in = intents[active];
    roll_noise = a * roll_noise + kick * rng.Normal();
    pitch_noise = a * pitch_noise + kick * rng.Normal();
    StickRow row;
    row.t = static_cast<msgs::TimeNs>(std::llround(ts * 1e9));
    row.mode = in.mode;
    row.roll = std::clamp(roll_noise, -1.0, 1.0);
    row.pitch = std::clamp(in.pitch + pitch_noise, -1.0, 1.0);
    row.yaw = in.yaw;
    row.throttle = in.throttle;
    plan.rows.push_back(row);
  }
  return plan;
}

}  // namespace boomerang::rig

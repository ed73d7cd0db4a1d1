#pragma once
// A scenario: everything one trial needs, as plain *Params structs. Built from YAML by
// rig/config/scenario_config.h; nothing here knows YAML.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "nav/flight_stack_params.h"
#include "physics/airframe.h"
#include "physics/environment.h"
#include "physics/sensors/barometer.h"
#include "physics/sensors/gps.h"
#include "physics/sensors/imu.h"
#include "physics/sensors/gps_spoofer.h"
#include "physics/sensors/jammer.h"
#include "physics/sensors/magnetometer.h"
#include "physics/sensors/rc_link.h"
#include "render/camera_params.h"
#include "render/world_params.h"

namespace boomerang::rig {

struct SensorSuiteParams {
  physics::ImuParams imu;
  physics::MagnetometerParams magnetometer;
  physics::BarometerParams barometer;
  physics::GpsParams gps;
  physics::RcLinkParams rc;
};

struct HomeParams {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // ground point of take-off, world ENU, m
  double yaw_deg = 0.0;  // heading at take-off, ENU: 0 = facing east, 90 = north, [-360, 360]
};

// How far the camera model the nav is given is from the camera that renders: the error
// of a real calibration (Monte Carlo trials vary it).
struct CameraCalibrationError {
  double focal_scale = 1.0;  // the nav's fx and fy are the true ones times this, [0.5, 2]
  Eigen::Vector2d principal_point_px = Eigen::Vector2d::Zero();  // added to the nav's cx, cy, px
};

// The downward camera and the ground it sees. Off unless the scenario or --video asks.
struct CameraSetup {
  bool enabled = false;
  std::string file;  // the camera YAML it came from
  render::CameraParams params;
  // No frames reach the nav from blackout_start_s for blackout_duration_s (a failed
  // link or a lens covered): the nav must bridge it on inertial dead reckoning. s, >= 0.
  double blackout_start_s = 0.0;
  double blackout_duration_s = 0.0;
  CameraCalibrationError calibration_error;  // only the nav's model; the rendering is exact
};

struct RecordParams {
  double rate_hz = 50.0;  // trajectory.csv rows per second; must divide the physics rate
};

struct Scenario {
  std::string name;          // from the file name unless `name:` says otherwise
  std::string path;          // the file it came from
  std::string description;
  int physics_rate_hz = 1000;  // physics ticks per second; divides 1e9
  double duration_s = 120.0;   // sim time limit; the outcome is `timeout` past it, > 0
  std::uint64_t seed = 1;      // default trial seed (--seed overrides)
  std::string airframe_file;   // where the airframe came from (empty: defaults)
  physics::AirframeParams airframe;
  physics::EnvironmentParams environment;
  SensorSuiteParams sensors;
  physics::JammerParams jammer;
  physics::GpsSpooferParams spoofer;
  HomeParams home;
  std::string gain_profile = "tuned";
  nav::FlightStackParams nav;  // estimator, gains (profile + overrides), mission
  CameraSetup camera;
  std::string world_file;       // the world YAML (default: data/worlds/generated.yaml)
  render::WorldParams world;    // the ground texture; its frame is the physics world frame
  RecordParams record;
};

}  // namespace boomerang::rig

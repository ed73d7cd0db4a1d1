#pragma once
// A scenario: everything one trial needs, as plain *Params structs. Built from YAML by
// rig/config/scenario_config.h; nothing here knows YAML.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nav/flight_controller/flight_controller_params.h"
#include "nav/flight_stack_params.h"
#include "physics/airframe.h"
#include "physics/environment.h"
#include "physics/sensors/barometer.h"
#include "physics/sensors/gps.h"
#include "physics/sensors/gps_spoofer.h"
#include "physics/sensors/imu.h"
#include "physics/sensors/jammer.h"
#include "physics/sensors/magnetometer.h"
#include "physics/sensors/rc_link.h"
#include "render/camera_params.h"
#include "render/world_params.h"
#include "rig/base/params.h"
#include "rig/companion/timing_params.h"
#include "rig/faults/fault_params.h"
#include "rig/link/serial_link_params.h"
#include "rig/pilot/pilot_params.h"
#include "rig/pilot/stick_timeline.h"

namespace boomerang::rig {

struct SensorSuiteParams {
  physics::ImuParams imu;
  physics::MagnetometerParams magnetometer;
  physics::BarometerParams barometer;
  physics::GpsParams gps;
  physics::RcLinkParams rc;
  // Whole-suite scales, for Monte Carlo trials: every white-noise figure, and every bias,
  // offset and drift figure, times a factor (1 = the datasheet values above). LoadScenario
  // applies them once (ScaleSensorNoise): the sensor models see the scaled figures.
  double noise_scale = 1.0;
  double bias_scale = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("imu", imu);
    a->Section("magnetometer", magnetometer);
    a->Section("barometer", barometer);
    a->Section("gps", gps);
    a->Section("rc", rc);
    a->Visit("noise_scale", noise_scale, "", Range::Between(0, 100));
    a->Visit("bias_scale", bias_scale, "", Range::Between(0, 100));
  }
};

struct HomeParams {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // ground point of take-off, world ENU, m
  double yaw_deg = 0.0;                                  // heading at take-off, ENU: 0 = facing east, 90 = north

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position_m", position_m, "m", Range::Any());
    a->Visit("yaw_deg", yaw_deg, "deg", Range::Between(-360, 360));
  }
};

// How far the camera model the nav is given is from the camera that renders: the error
// of a real calibration (Monte Carlo trials vary it).
struct CameraCalibrationError {
  double focal_scale = 1.0;                                      // the nav's fx and fy are the true ones times this
  Eigen::Vector2d principal_point_px = Eigen::Vector2d::Zero();  // added to the nav's cx, cy, px

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("focal_scale", focal_scale, "", Range::Between(0.5, 2.0));
    a->Visit("principal_point_px", principal_point_px, "px", Range::Between(-1000, 1000));
  }
};

// No frames reach the nav from start_s for duration_s (a failed link or a lens
// covered): the nav must bridge it on inertial dead reckoning. The camera's `off` fault
// by another name: LoadScenario adds it to the scenario's faults.
struct CameraBlackout {
  double start_s = 0.0;
  double duration_s = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("start_s", start_s, "s", Range::NonNegative());
    a->Visit("duration_s", duration_s, "s", Range::NonNegative());
  }
};

// The downward camera and the ground it sees. Off unless the scenario or --video asks.
struct CameraSetup {
  bool enabled = false;
  std::string file;  // the camera YAML it came from (the scenario's keys go on top of it)
  render::CameraParams params;
  CameraBlackout blackout;
  CameraCalibrationError calibration_error;  // only the nav's model; the rendering is exact

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("file", file);
    a->Visit("enabled", enabled);
    a->Section("blackout", blackout);
    a->Section("calibration_error", calibration_error);
    a->Inline(params);
  }
};

struct RecordParams {
  double rate_hz = 50.0;  // trajectory.csv rows per second; must divide the physics rate

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
  }
};

struct Scenario {
  std::string name;  // from the file name unless `name:` says otherwise
  std::string path;  // the file it came from
  std::string description;
  int physics_rate_hz = 1000;  // physics ticks per second; divides 1e9
  double duration_s = 120.0;   // sim time limit; the outcome is `timeout` past it
  std::uint64_t seed = 1;      // default trial seed (--seed overrides)
  // The rig's judgement of where the flight ended (rig/ending.h): within this of the
  // take-off point is home (and, landed, a trial's success), m.
  double success_radius_m = 5.0;
  std::string airframe_file;  // where the airframe came from (empty: defaults)
  physics::AirframeParams airframe;
  physics::EnvironmentParams environment;
  SensorSuiteParams sensors;
  physics::JammerParams jammer;
  physics::GpsSpooferParams spoofer;
  HomeParams home;
  std::string gain_profile = "tuned";
  nav::FlightStackParams nav;  // estimator, gains (profile + overrides), mission
  CameraSetup camera;
  std::string world_file;     // the world YAML (default: data/worlds/generated.yaml)
  render::WorldParams world;  // the ground texture; its frame is the physics world frame
  RecordParams record;
  // The timing: `ideal` (one stack, zero time) or two computers on a serial link, the
  // companion's vision taking time (docs/timing.md). The link and the flight controller
  // matter only with two computers.
  TimingParams timing;
  link::SerialLinkParams link;
  nav::FlightControllerParams flight_controller;
  // Injected faults (rig/faults/fault_params.h, docs/faults.md), in the order they act.
  std::vector<FaultParams> faults;
  // Who flies the sticks before the jam (docs/pilot.md); the timeline read when the
  // scenario is loaded (null without a pilot), shared by the trials that fly it.
  PilotParams pilot;
  std::shared_ptr<const StickTimeline> stick_timeline;

  // The keys of the scenario's top level itself; each section has its own list, bound by
  // LoadScenario (rig/config/scenario_config.cpp), and documented by `boomerang params`.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", name);
    a->Visit("description", description);
    a->Visit("physics_rate_hz", physics_rate_hz, "Hz", Range::Between(1, 100000));
    a->Check(physics_rate_hz > 0 && 1'000'000'000 % physics_rate_hz == 0, "physics_rate_hz",
             "must divide one second into whole nanoseconds");
    a->Visit("duration_s", duration_s, "s", Range::Between(1e-3, 1e6));
    a->Visit("seed", seed);
    a->Visit("success_radius_m", success_radius_m, "m", Range::Positive());
    a->Items("faults", faults);
  }
};

}  // namespace boomerang::rig

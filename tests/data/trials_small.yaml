# A Monte Carlo run small enough for the test suite: a 40 m hop on the generated world with
# a tiny camera, the jammer met 20-30 m out, and every kind of variable sampled (a
# per-trial world seed included). Used by tests/tools/trials_test.sh and the trials unit
# tests; its numbers mean nothing about the navigation.
description: small trials fixture for the tests
duration_s: 90
seed: 7
success_radius_m: 5
airframe: {file: ../../data/airframes/phantom.yaml}
home: {position_m: [10, -20], yaw_deg: 30}
world: ../../data/worlds/generated.yaml
environment:
  wind: {speed_mps: 1.0, direction_from_deg: 200}
jammer:
  center_m: [10, -20]
  radius_m: 1000
  switch_on_distance_m: 25
camera:
  file: ../../data/cameras/imx219_640x480.yaml
  enabled: true
  rate_hz: 5
  width: 160
  height: 120
mission:
  takeoff_height_m: 12
  climb_speed_mps: 3
  descent_speed_mps: 2
  route:
    - {position_m: [40, 0, 12]}
  end_action: return_and_land
  on_jam: return_home
  return_route: direct
trials:
  route_beyond_jammer_m: 10
  report_parameter: wind_speed_mps
  vary:
    wind_speed_mps: {range: [0, 3]}
    wind_direction_deg: {range: [0, 360]}
    gust_w20_mps: {range: [0, 1]}
    jammer_distance_m: {range: [20, 30]}
    cruise_altitude_m: {range: [10, 14]}
    route_rotation_deg: {range: [-20, 20]}
    sensor_noise_scale: {list: [0.5, 1, 2]}
    sensor_bias_scale: {range: [0.5, 2]}
    camera_focal_error: {range: [-0.01, 0.01]}
    camera_cx_error_px: {range: [-1, 1]}
    brightness: {range: [0.8, 1.2]}
    contrast: {range: [0.8, 1.2]}
    world_seed: {range: [1, 1000]}

# Monte Carlo return home after a synthetic pilot's flight over Autzen (issue 19;
# docs/pilot.md):
#   boomerang trials data/scenarios/trials_pilot_autzen.yaml -n 100 --jobs 2 --out out/pilot
# Take-off from the parking lot south-east of the stadium (return_home_autzen's home); the
# seeded pilot flies a random outbound path in position mode (legs, curves, loops, height
# changes inside the orthophoto less a 100 m margin), with a reaction lag and stick
# tremor; the jammer (5 km disc on home) switches on when the planned path ends, and GPS
# and RC stay gone. The mission retraces the path flown, as the nav estimated it, and
# lands. Varied: the pilot's path length, turniness, speed and altitude band, the wind,
# the sensors, the camera's calibration and lighting.
description: Monte Carlo return home after a synthetic pilot's wandering flight over Autzen
duration_s: 1200
seed: 1
success_radius_m: 5
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [150, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 250}
  turbulence: {enabled: true, w20_mps: 3.0}
jammer:
  center_m: [150, -60]
  radius_m: 5000
control:
  profile: tuned
  autopilot: {max_speed_mps: 10, max_tilt_deg: 15}  # a gentle tilt keeps the camera on mapped ground
  manual: {max_speed_mps: 8}
camera:
  enabled: true
  rate_hz: 10
pilot:
  model:
    enabled: true
    path_length_m: 900
    turniness: 0.5
    speed_mps: 6
    altitude_min_m: 80
    altitude_max_m: 130
    area_min_m: [-395, -568]   # the orthophoto (990 m x 1337 m about the origin) less 100 m
    area_max_m: [395, 568]
    jammer_at_end: true
mission:
  descent_speed_mps: 2
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5
  max_mission_s: 1100
trials:
  report_parameter: pilot_path_length_m
  wall_timeout_s: 900
  vary:
    pilot_path_length_m: {range: [600, 1200]}
    pilot_turniness: {range: [0.2, 0.8]}
    pilot_speed_mps: {range: [4, 8]}
    pilot_altitude_min_m: {range: [70, 100]}
    pilot_altitude_max_m: {range: [110, 140]}
    wind_speed_mps: {range: [0, 6]}
    wind_direction_deg: {range: [0, 360]}
    gust_w20_mps: {range: [0, 3]}
    sensor_noise_scale: {range: [0.8, 1.25]}
    sensor_bias_scale: {range: [0.8, 1.25]}
    camera_focal_error: {range: [-0.005, 0.005]}
    camera_cx_error_px: {range: [-2, 2]}
    camera_cy_error_px: {range: [-2, 2]}
    brightness: {range: [0.85, 1.15]}
    contrast: {range: [0.85, 1.15]}

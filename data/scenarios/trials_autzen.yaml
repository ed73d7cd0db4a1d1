# Monte Carlo return-home trials over the Autzen orthophoto (issue 6):
#   boomerang trials data/scenarios/trials_autzen.yaml -n 300 --jobs 2 --out out/trials
# The mission of return_home_autzen.yaml, with what a real flight does not control varied
# from trial to trial. Take-off in the south-east corner of the stadium's east parking lot;
# a straight outbound leg north-west, mapped while GPS is good; a jammer (5 km disc centred
# on home) switches on when the drone is 500-900 m from home, and GPS and the RC link stay
# gone until touchdown. The leg goes 100 m beyond the meeting point, so the jam is always met
# before the leg's end; its bearing keeps the camera over the orthophoto (the north-west
# corner is 1.13 km away, at a bearing of -50.6 deg).
description: Monte Carlo return home over the Autzen orthophoto (wind, jammer distance, altitude, sensors, camera)
duration_s: 900
seed: 1
success_radius_m: 5  # landed within this of take-off: home, a success
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [390, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 250}
  turbulence: {enabled: true, w20_mps: 3.0}
jammer:
  center_m: [390, -60]
  radius_m: 5000
  switch_on_distance_m: 700
control:
  profile: tuned
  autopilot: {max_speed_mps: 10, max_tilt_deg: 15}  # a gentle tilt keeps the camera on mapped ground
camera:
  enabled: true
  rate_hz: 10
mission:
  takeoff_height_m: 110
  climb_speed_mps: 3
  descent_speed_mps: 2
  route:
    - {position_m: [-610, 510, 110]}  # bearing -50 deg, 800 m: replaced per trial by the jammer's leg
  end_action: return_and_land
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5
  max_mission_s: 850
trials:
  route_beyond_jammer_m: 100
  report_parameter: wind_speed_mps
  wall_timeout_s: 900
  vary:
    wind_speed_mps: {range: [0, 8]}
    wind_direction_deg: {range: [0, 360]}
    gust_w20_mps: {range: [0, 3]}
    jammer_distance_m: {range: [500, 900]}
    jammer_bearing_deg: {range: [-53, -48]}
    cruise_altitude_m: {range: [80, 150]}
    sensor_noise_scale: {range: [0.8, 1.25]}
    sensor_bias_scale: {range: [0.8, 1.25]}
    camera_focal_error: {range: [-0.005, 0.005]}
    camera_cx_error_px: {range: [-2, 2]}
    camera_cy_error_px: {range: [-2, 2]}
    brightness: {range: [0.85, 1.15]}
    contrast: {range: [0.85, 1.15]}

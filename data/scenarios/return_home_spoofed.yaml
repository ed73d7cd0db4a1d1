# The Autzen return-home mission, but instead of a jammer a spoofer: at 100 s, on the
# second leg, the GPS position jumps 72 m south-east while the fix still looks healthy
# (and the RC link stays up). The filter's gate refuses the jump; the camera's map agrees
# with the estimate, not with the GPS, so the nav declares the GPS spoofed, stops using
# it and returns home over its map as if jammed.
description: the Autzen mission with a GPS that jumps 72 m away on the way out
duration_s: 600
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [150, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 250}
  turbulence: {enabled: true, w20_mps: 3.0}
spoofer:
  offset_m: [60, -40]
  start_time_s: 100
  ramp_s: 0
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
    - {position_m: [0, 510, 110]}
    - {position_m: [-400, 510, 110]}
  end_action: return_and_land
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5

# The paper's Fig. 1 scenario flown by hand (issue 19; docs/pilot.md): a pilot takes off in
# altitude mode and flies the outbound path in position mode on the sticks of a stick
# timeline (data/pilots/fig1_autzen.csv): north, a curve to the west with a 20 m climb, a
# full loop, on west. The camera maps the ground along whatever was flown. A jammer
# (5 km disc centred on home) switches on when the drone is 560 m from home, after the
# loop; GPS and the RC link stay gone until touchdown. The mission takes over (on_jam:
# return_home) and retraces the path flown, loop included, as the nav estimated it,
# localising on its map, and lands on the take-off point.
description: Fig. 1 flown by sticks over Autzen, jammed far out, home over the flown loop
duration_s: 900
seed: 1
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
  switch_on_distance_m: 560
control:
  profile: tuned
  autopilot: {max_speed_mps: 10, max_tilt_deg: 15}  # a gentle tilt keeps the camera on mapped ground
  manual: {max_speed_mps: 8}
camera:
  enabled: true
  rate_hz: 10
pilot:
  timeline: ../pilots/fig1_autzen.csv
  interpolation: linear
mission:
  descent_speed_mps: 2
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5
  max_mission_s: 850

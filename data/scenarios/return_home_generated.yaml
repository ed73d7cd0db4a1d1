# The return-home mission on the generated default world (no data pack needed): take off,
# climb to 110 m, fly 2 km north-east with a 3 m/s wind and Dryden gusts, mapping the
# ground while GPS is good. The jammer is met out there: it switches on at 225 s, when the
# drone is about 1.9 km out, and its 5 km radius covers the whole world, so GPS and the RC
# link stay gone all the way home. The nav returns over the mapped corridor, localising
# on its map, and lands on the take-off point.
description: return home over the generated world after GPS and RC are jammed 2 km out
duration_s: 800
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [0, 0], yaw_deg: 45}
world: ../worlds/generated.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 300}
  turbulence: {enabled: true, w20_mps: 3.0}
jammer:
  center_m: [1420, 1420]
  radius_m: 5000
  start_time_s: 225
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
    - {position_m: [1420, 1420, 110]}
  end_action: return_and_land
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5

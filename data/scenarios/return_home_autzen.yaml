# The mission the rig exists for, over the real orthophoto (Autzen Stadium, Eugene, OR;
# the data pack's ground/autzen). Take off in the south-east parking lot, climb to 110 m,
# fly 910 m of outbound route (north past the stadium's east stands, then west) with a
# 3 m/s wind and Dryden gusts, mapping the ground while GPS is good. The jammer is met at
# the far end: it switches on at 128 s, when the drone has flown about 800 m, and its
# 3 km radius covers the whole field, so GPS and the RC link stay gone all the way home.
# The nav turns home over the mapped corridor, localising on its map, finds the take-off
# point and lands on it.
description: return home over the Autzen orthophoto after GPS and RC are jammed
duration_s: 600
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [150, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 250}
  turbulence: {enabled: true, w20_mps: 3.0}
jammer:
  center_m: [-400, 510]
  radius_m: 3000
  start_time_s: 128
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

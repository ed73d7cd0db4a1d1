# return_home_autzen.yaml with the jam met 300 m beyond the orthophoto's west edge: the
# outbound leg flies on over the no-data fill (x < -495 m in the world; the leg ends at
# world x = -810 m), where the camera sees nothing and mapping stops, and the return starts
# there. The estimate dead-reckons on the IMU until the camera is back over mapped ground
# (the integrity monitor calls it degraded 10 s after the last fix, and lost past 50 m of
# sigma or 90 s without aiding: docs/failsafes.md). It either re-acquires the map on the
# retraced route and gets home, or the lost-position failsafe lands it where it was lost.
description: return home over Autzen from 300 m beyond the orthophoto edge (dead reckoning back to the map)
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
  center_m: [-800, 450]
  radius_m: 3000
  switch_on_distance_m: 1080  # from home: 7 m before the leg's end, 308 m past the edge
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
    - {position_m: [-960, 510, 110]}  # world x = -810 m: 315 m beyond the west edge
  end_action: return_and_land
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5

# return_home_autzen.yaml with the camera dark from the jam on (a lens covered, a failed
# CSI link): the map cannot help, the estimate dead-reckons on the IMU. The integrity
# monitor (nav.health, docs/failsafes.md) calls it degraded 10 s after the last fix and
# lost once its sigma passes 50 m; the lost-position failsafe climbs 20 m, waits 30 s
# for a fix that cannot come, and lands where it is (`ending: short`, reason `lost`)
# instead of flying on an estimate with no support (before it: a timeout 1.6 km away).
description: return home over Autzen with the camera dark from the jam on (the lost-position failsafe lands it)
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
faults:
  - {component: camera, type: "off", start_s: 128}  # dark from the jam on, to the end (docs/faults.md)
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

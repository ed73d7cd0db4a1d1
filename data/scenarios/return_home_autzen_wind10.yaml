# return_home_autzen.yaml in a 10 m/s wind from the same direction (250 deg), a
# Phantom-class airframe's rated limit. At the route's 15 deg tilt cap the airframe's
# airspeed tops out near 9.5 m/s, so it cannot hold its take-off point, let alone fly
# into it: the headway guard (mission.headway, docs/failsafes.md) raises the tilt
# allowance 5 deg at a time toward 30 deg when the estimated progress toward the target
# falls below 1 m/s. Same uniform wind at every height as the base scenario.
description: return home over Autzen in a 10 m/s wind (the headway guard raises the tilt)
duration_s: 600
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [150, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 10.0, direction_from_deg: 250}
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

# return_home_autzen.yaml in a 14 m/s wind from the same direction (250 deg), the same
# at every height: beyond a Phantom-class airframe's 10 m/s rating, and beyond what the
# route's 15 deg tilt cap can fly against (about 9.5 m/s of airspeed). The headway guard
# (mission.headway, docs/failsafes.md) raises the tilt allowance to 30 deg (about
# 15.4 m/s of airspeed: little margin), then descends to 40 m, and lands where it is
# when it still cannot make headway: short of home (`ending: short`, reason `wind`),
# never blown off its map.
description: return home over Autzen in a 14 m/s wind (the headway guard gets it home or lands it short)
duration_s: 600
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [150, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 14.0, direction_from_deg: 250}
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

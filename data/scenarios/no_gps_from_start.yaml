# GPS jammed from the ground up: the estimator starts at the take-off point (the first
# picture defines the map frame), the map grows from visual odometry, and the drone flies
# a 400 m square loop (100 m sides) at 80 m on the camera, IMU, barometer and
# magnetometer alone, closes the loop on its own map over the start, and lands back on
# the take-off point. On the generated world, so it needs no data pack.
description: a 400 m loop and landing with no GPS at any time
duration_s: 400
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [-300, 200], yaw_deg: 0}
world: ../worlds/generated.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 2.0, direction_from_deg: 220}
  turbulence: {enabled: true, w20_mps: 2.0}
jammer:
  center_m: [-300, 200]
  radius_m: 5000
control:
  profile: tuned
  autopilot: {max_speed_mps: 8, max_tilt_deg: 15}  # a gentle tilt keeps the camera on mapped ground
camera:
  enabled: true
  rate_hz: 10
mission:
  takeoff_height_m: 80
  climb_speed_mps: 3
  descent_speed_mps: 2
  route:
    - {position_m: [100, 0, 80]}
    - {position_m: [100, 100, 80]}
    - {position_m: [0, 100, 80]}
    - {position_m: [0, 0, 80]}
  end_action: land
  on_jam: continue
  home_hold_s: 5

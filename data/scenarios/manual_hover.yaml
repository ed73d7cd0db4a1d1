# A pilot on the sticks over the hover scenario's field, in its 3 m/s wind with
# turbulence and full sensor noise (data/pilots/hover_hold_return.csv; docs/pilot.md): a
# take-off in altitude mode, 27 m north in position mode, the sticks released (the
# position holds), and the return switch flipped with GPS good: home on GPS, land. No
# camera, no jammer.
description: manual take-off, position hold in the wind, return switch with GPS good
duration_s: 120
seed: 1
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [0, 0], yaw_deg: 90}
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 270}
  turbulence: {enabled: true, w20_mps: 3.0}
control: {profile: tuned}
pilot:
  timeline: ../pilots/hover_hold_return.csv
mission:
  on_jam: return_home
  home_hold_s: 3

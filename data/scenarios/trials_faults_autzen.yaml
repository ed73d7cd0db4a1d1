# A fault campaign over Autzen (issue 18; docs/faults.md): the Monte Carlo trials of
# trials_autzen.yaml, each with one fault injected (every component and type the fault
# table has, but the link's: those need the two computers, trials_faults_link.yaml), at a
# random time between the climb and the return's end, of a random severity, for the rest
# of the flight:
#   boomerang trials data/scenarios/trials_faults_autzen.yaml -n 200 --jobs 2 --out out/faults
#   /usr/bin/python3 tools/fault-campaign-table.py out/faults
description: Fault campaign over the Autzen orthophoto (one random fault per trial, on top of trials_autzen.yaml's variations)
duration_s: 900
seed: 1
success_radius_m: 5  # landed within this of take-off: home, a success
airframe: {file: ../airframes/phantom.yaml}
home: {position_m: [390, -60], yaw_deg: 0}
world: ../worlds/autzen.yaml
environment:
  ground_altitude_m: 130
  wind: {speed_mps: 3.0, direction_from_deg: 250}
  turbulence: {enabled: true, w20_mps: 3.0}
jammer:
  center_m: [390, -60]
  radius_m: 5000
  switch_on_distance_m: 700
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
    - {position_m: [-610, 510, 110]}  # bearing -50 deg, 800 m: replaced per trial by the jammer's leg
  end_action: return_and_land
  on_jam: return_home
  return_route: retrace
  home_hold_s: 5
  max_mission_s: 850
trials:
  route_beyond_jammer_m: 100
  report_parameter: fault_severity
  wall_timeout_s: 900
  vary:
    wind_speed_mps: {range: [0, 8]}
    wind_direction_deg: {range: [0, 360]}
    gust_w20_mps: {range: [0, 3]}
    jammer_distance_m: {range: [500, 900]}
    jammer_bearing_deg: {range: [-53, -48]}
    cruise_altitude_m: {range: [80, 150]}
    sensor_noise_scale: {range: [0.8, 1.25]}
    sensor_bias_scale: {range: [0.8, 1.25]}
    camera_focal_error: {range: [-0.005, 0.005]}
    camera_cx_error_px: {range: [-2, 2]}
    camera_cy_error_px: {range: [-2, 2]}
    brightness: {range: [0.85, 1.15]}
    contrast: {range: [0.85, 1.15]}
    fault:
      list: [gyro.off, gyro.stuck, gyro.noise, gyro.bias, gyro.drift, gyro.scale, gyro.delay, gyro.intermittent,
             accel.off, accel.stuck, accel.noise, accel.bias, accel.drift, accel.scale, accel.delay, accel.intermittent,
             mag.off, mag.stuck, mag.noise, mag.bias, mag.drift, mag.scale, mag.delay, mag.intermittent,
             baro.off, baro.stuck, baro.noise, baro.bias, baro.drift, baro.scale, baro.delay, baro.intermittent,
             gps.off, gps.stuck, gps.noise, gps.bias, gps.drift, gps.delay, gps.intermittent,
             rc.off, rc.delay, rc.intermittent,
             camera.off, camera.noise, camera.delay, camera.intermittent, camera.frozen, camera.dark,
             camera.overexposed, camera.fog,
             motor.off, motor.thrust_loss]
    fault_motor: {range: [0, 3]}
    fault_axis: {list: [all, x, y, z]}
    fault_start_s: {range: [45, 250]}
    fault_severity: {range: [0.2, 1]}

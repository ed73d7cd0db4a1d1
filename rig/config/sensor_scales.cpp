// The sensor suite's noise and bias scales (sensors.noise_scale, sensors.bias_scale).
#include "rig/config/scenario_config.h"

namespace boomerang::rig {

void ScaleSensorNoise(SensorSuiteParams& p, double noise_scale, double bias_scale) {
  p.imu.accel_noise_density *= noise_scale;
  p.imu.gyro_noise_density *= noise_scale;
  p.magnetometer.noise_sigma_T *= noise_scale;
  p.barometer.noise_sigma_pa *= noise_scale;
  p.gps.horizontal_white_sigma_m *= noise_scale;
  p.gps.vertical_white_sigma_m *= noise_scale;
  p.gps.velocity_sigma_mps *= noise_scale;

  p.imu.accel_bias_rw_density *= bias_scale;
  p.imu.accel_bias_initial_sigma *= bias_scale;
  p.imu.gyro_bias_rw_density *= bias_scale;
  p.imu.gyro_bias_initial_sigma *= bias_scale;
  p.magnetometer.hard_iron_bias_T *= bias_scale;
  p.barometer.bias_rw_density *= bias_scale;
  p.barometer.offset_pa *= bias_scale;
  p.gps.horizontal_gm_sigma_m *= bias_scale;
  p.gps.vertical_gm_sigma_m *= bias_scale;
}

}  // namespace boomerang::rig

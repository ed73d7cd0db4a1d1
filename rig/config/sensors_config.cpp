// YAML -> sensor Params.
#include "rig/config/scenario_config.h"

namespace boomerang::rig {

void BindSensors(ConfigNode& n, SensorSuiteParams& p) {
  ConfigNode imu = n.Child("imu");
  imu.Get("rate_hz", p.imu.rate_hz, Range::Positive());
  imu.Get("accel_noise_density", p.imu.accel_noise_density, Range::NonNegative());
  imu.Get("accel_bias_rw_density", p.imu.accel_bias_rw_density, Range::NonNegative());
  imu.Get("accel_bias_initial_sigma", p.imu.accel_bias_initial_sigma, Range::NonNegative());
  imu.Get("accel_range", p.imu.accel_range, Range::NonNegative());
  imu.Get("gyro_noise_density", p.imu.gyro_noise_density, Range::NonNegative());
  imu.Get("gyro_bias_rw_density", p.imu.gyro_bias_rw_density, Range::NonNegative());
  imu.Get("gyro_bias_initial_sigma", p.imu.gyro_bias_initial_sigma, Range::NonNegative());
  imu.Get("gyro_range", p.imu.gyro_range, Range::NonNegative());
  imu.Finish();

  ConfigNode mag = n.Child("magnetometer");
  mag.Get("rate_hz", p.magnetometer.rate_hz, Range::Positive());
  mag.Get("field_intensity_T", p.magnetometer.field_intensity_T, Range::Between(1e-12, 1e-4));
  mag.Get("declination_deg", p.magnetometer.declination_deg, Range::Between(-180, 180));
  mag.Get("inclination_deg", p.magnetometer.inclination_deg, Range::Between(-90, 90));
  mag.Get("noise_sigma_T", p.magnetometer.noise_sigma_T, Range::NonNegative());
  mag.Get("hard_iron_bias_T", p.magnetometer.hard_iron_bias_T);
  mag.Finish();

  ConfigNode baro = n.Child("barometer");
  baro.Get("rate_hz", p.barometer.rate_hz, Range::Positive());
  baro.Get("noise_sigma_pa", p.barometer.noise_sigma_pa, Range::NonNegative());
  baro.Get("bias_rw_density", p.barometer.bias_rw_density, Range::NonNegative());
  baro.Get("offset_pa", p.barometer.offset_pa, Range::Between(-1e5, 1e5));
  baro.Finish();

  ConfigNode gps = n.Child("gps");
  gps.Get("rate_hz", p.gps.rate_hz, Range::Positive());
  gps.Get("latency_s", p.gps.latency_s, Range::Between(0, 1));
  gps.Get("horizontal_white_sigma_m", p.gps.horizontal_white_sigma_m, Range::NonNegative());
  gps.Get("horizontal_gm_sigma_m", p.gps.horizontal_gm_sigma_m, Range::NonNegative());
  gps.Get("vertical_white_sigma_m", p.gps.vertical_white_sigma_m, Range::NonNegative());
  gps.Get("vertical_gm_sigma_m", p.gps.vertical_gm_sigma_m, Range::NonNegative());
  gps.Get("gm_time_constant_s", p.gps.gm_time_constant_s, Range::Positive());
  gps.Get("velocity_sigma_mps", p.gps.velocity_sigma_mps, Range::NonNegative());
  gps.Get("reacquisition_s", p.gps.reacquisition_s, Range::NonNegative());
  gps.Get("satellites", p.gps.satellites, Range::Between(0, 255));
  gps.Finish();

  ConfigNode rc = n.Child("rc");
  rc.Get("rate_hz", p.rc.rate_hz, Range::Positive());
  rc.Finish();

  // Whole-suite scales, for Monte Carlo trials: every white-noise figure, and every bias,
  // offset and drift figure, times a factor (1 = the datasheet values above).
  double noise_scale = 1.0, bias_scale = 1.0;
  n.Get("noise_scale", noise_scale, Range::Between(0, 100));
  n.Get("bias_scale", bias_scale, Range::Between(0, 100));
  ScaleSensorNoise(p, noise_scale, bias_scale);
  n.Finish();
}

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

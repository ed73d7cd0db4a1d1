# physics/sensors tests: noise statistics, bias random walks, geometry, determinism.
boomerang_test(sensors_tests
  SOURCES
    barometer_test.cpp
    gauss_markov_test.cpp
    gps_test.cpp
    imu_test.cpp
    isa_test.cpp
    gps_spoofer_test.cpp
    jammer_test.cpp
    magnetometer_test.cpp
    rc_link_test.cpp
  LINKS boomerang_sensors
  LABELS physics)

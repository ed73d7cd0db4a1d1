# physics/sensors: noisy sensor models, the electromagnetic jammer and the GPS spoofer. They read only
# physics/truth.h (header-only), so this library does not need Bullet.
boomerang_library(boomerang_sensors
  SOURCES
    barometer.cpp
    gauss_markov.cpp
    gps.cpp
    gps_spoofer.cpp
    imu.cpp
    isa.cpp
    jammer.cpp
    magnetometer.cpp
    rc_link.cpp
  LINKS boomerang_base Eigen3::Eigen)

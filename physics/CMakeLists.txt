# physics: Bullet world, airframe and motors, environment (gravity, air, wind, turbulence)
boomerang_library(boomerang_physics
  SOURCES
    airframe.cpp
    bare_bullet.cpp
    bullet_scene.cpp
    dryden_turbulence.cpp
    environment.cpp
    motor.cpp
    world.cpp
  LINKS boomerang_base boomerang_bullet Eigen3::Eigen)

add_subdirectory(sensors)

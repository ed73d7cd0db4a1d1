cmake_minimum_required(VERSION 3.22)
project(boomerang VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BOOMERANG_WITH_EGL "Build the EGL offscreen renderer" ON)
option(BOOMERANG_WITH_MPI "Build MPI support for distributed trials (where OpenMPI is found)" ON)
option(BOOMERANG_BUILD_TESTS "Build the Catch2 test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BoomerangTargets)

# Double-precision Bullet: the flight dynamics and the state hash are computed in double.
find_package(Bullet CONFIG REQUIRED NAMES BulletConfig-float64 Bullet
             CONFIGS BulletConfig-float64.cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio features2d calib3d)
find_package(Threads REQUIRED)
# Distributed trials (`mpirun -np K boomerang trials ...`) where OpenMPI is installed;
# without it, --shard I/K and trials-merge still split a run across machines.
if(BOOMERANG_WITH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "boomerang: no MPI found (apt-get install libopenmpi-dev): trials run without mpirun support")
    set(BOOMERANG_WITH_MPI OFF)
  else()
    message(STATUS "boomerang: MPI found: mpirun -np K boomerang trials ... is supported")
  endif()
endif()

# Bullet's config file gives plain variables; wrap them in one imported target.
add_library(boomerang_bullet INTERFACE)
target_compile_definitions(boomerang_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_include_directories(boomerang_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(BOOMERANG_${lib}_LIB NAMES ${lib} REQUIRED PATHS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
  target_link_libraries(boomerang_bullet INTERFACE ${BOOMERANG_${lib}_LIB})
endforeach()

add_subdirectory(rig)
add_subdirectory(physics)
add_subdirectory(nav)
add_subdirectory(render)
add_subdirectory(tools)

# The layering (docs/architecture.md), checked on every configure: rig/base links nothing
# of the project; physics and render link only themselves and rig/base; the nav stack
# sees messages only, so it never links physics, render, the rig or the tools.
boomerang_check_layer(rig/base ALLOW "^boomerang_base$")
boomerang_check_layer(physics ALLOW "^boomerang_base$" "^boomerang_physics" "^boomerang_sensors$" "^boomerang_bullet$")
boomerang_check_layer(render ALLOW "^boomerang_base$" "^boomerang_render$")
boomerang_check_layer(nav ALLOW "^boomerang_base$" "^boomerang_nav")

if(BOOMERANG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

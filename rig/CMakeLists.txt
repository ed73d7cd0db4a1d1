# rig: the orchestrator. Clock, task rates, bus, scenarios, the trial loop, recording,
# metrics and the state hash; below everything, rig/base (the shared vocabulary).
add_subdirectory(base)
add_subdirectory(link)

# Strict YAML binding (only rig parses YAML).
boomerang_library(boomerang_config
  SOURCES config/config_node.cpp
  LINKS yaml-cpp Eigen3::Eigen)

# Clock, task rates, bus, state hash: the deterministic core of the trial loop.
boomerang_library(boomerang_rig_core
  SOURCES clock.cpp rate.cpp state_hash.cpp
  LINKS boomerang_base)

# Without EGL there is no renderer (and no camera: asking for one is a clear error).
if(BOOMERANG_WITH_EGL)
  set(BOOMERANG_CAMERA_TASK camera_task.cpp)
  set(BOOMERANG_RENDER_LIB boomerang_render)
else()
  set(BOOMERANG_CAMERA_TASK camera_task_unavailable.cpp)
  set(BOOMERANG_RENDER_LIB "")
endif()

# The pilots: stick timelines (CSV, read when a scenario is loaded) and the synthetic
# pilot's planner (a timeline of its own, made when a trial starts).
boomerang_library(boomerang_pilot
  SOURCES pilot/stick_timeline.cpp pilot/pilot_model.cpp pilot/gamepad.cpp
  LINKS boomerang_base boomerang_nav_control Eigen3::Eigen)

# Scenario files -> Params (the only place YAML meets the modules' Params). It uses the
# renderer's camera model to give the nav its camera intrinsics.
boomerang_library(boomerang_scenario
  SOURCES config/scenario_config.cpp config/scenario_keys.cpp config/sensor_scales.cpp faults/fault_params.cpp
  LINKS boomerang_config boomerang_render_config boomerang_physics boomerang_sensors boomerang_nav
        boomerang_nav_flight_controller boomerang_link boomerang_pilot ${BOOMERANG_RENDER_LIB})
target_compile_definitions(boomerang_scenario PRIVATE BOOMERANG_WITH_EGL=$<BOOL:${BOOMERANG_WITH_EGL}>)
# The companion's compute profiles (docs/timing.md): data files, built in so that a
# scenario anywhere finds them.
boomerang_embed_text(boomerang_scenario ../data/compute/pc.yaml boomerang::rig kComputeProfilePc)
boomerang_embed_text(boomerang_scenario ../data/compute/jetson_tx2.yaml boomerang::rig kComputeProfileJetsonTx2)

# The trial loop, recording, metrics and reports: the only code that sees both truth
# and the nav stack.
boomerang_library(boomerang_rig
  SOURCES trial.cpp ${BOOMERANG_CAMERA_TASK} flight_metrics.cpp flight_outputs.cpp trajectory_recorder.cpp trajectory_plot.cpp plot_axes.cpp vision_log.cpp
          timing_log.cpp two_computers.cpp ending.cpp companion/compute_model.cpp companion/frame_pipeline.cpp
          faults/fault_injector.cpp faults/fault_severity.cpp
  LINKS boomerang_rig_core boomerang_scenario boomerang_physics boomerang_sensors boomerang_nav
        boomerang_nav_flight_controller boomerang_link ${BOOMERANG_RENDER_LIB}
        nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

include(${CMAKE_CURRENT_SOURCE_DIR}/config/render_config.cmake)

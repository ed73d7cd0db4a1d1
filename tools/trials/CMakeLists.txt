# tools/trials: the Monte Carlo trials (`boomerang trials`).

# --- The report picture (report.png): pure drawing, four panels through rig::PlotAxes.
# It draws the shared orthophoto under the tracks, so it links the renderer's library
# (this folder is added only with BOOMERANG_WITH_EGL).
boomerang_library(boomerang_trials_report
  SOURCES trials_report.cpp
  LINKS boomerang_rig boomerang_render opencv_imgproc opencv_imgcodecs)
# --- end of the report picture.

# --- The runner: sampling, one trial -> one results line, resume, parts, the summary.
boomerang_library(boomerang_trials
  SOURCES trials_config.cpp trial_sampler.cpp trial_record.cpp results_file.cpp trials_summary.cpp
          trials_progress.cpp trials_run.cpp
  LINKS boomerang_rig boomerang_scenario boomerang_config boomerang_base nlohmann_json::nlohmann_json Threads::Threads)
if(BOOMERANG_WITH_EGL)
  target_link_libraries(boomerang_trials PUBLIC boomerang_trials_report)
endif()
target_compile_definitions(boomerang_trials PRIVATE BOOMERANG_WITH_EGL=$<BOOL:${BOOMERANG_WITH_EGL}>)

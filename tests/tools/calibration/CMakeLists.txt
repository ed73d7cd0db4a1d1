# The synthetic calibration target and `boomerang calibrate` end to end: they render, so
# they need EGL (Mesa's llvmpipe here).
if(NOT BOOMERANG_WITH_EGL)
  return()
endif()
boomerang_test(calibration_tests
  SOURCES calibration_target_test.cpp
  LINKS boomerang_calibration_target boomerang_calibrate_tools boomerang_nav_vision opencv_imgcodecs opencv_calib3d
  LABELS tools)

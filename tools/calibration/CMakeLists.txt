# The synthetic chessboard target (/drone/camera/calibration): needs the renderer, so it
# is built only with BOOMERANG_WITH_EGL.
if(BOOMERANG_WITH_EGL)
  boomerang_library(boomerang_calibration_target
    SOURCES calibration_target.cpp
    LINKS boomerang_render boomerang_base Eigen3::Eigen opencv_core opencv_imgproc)
endif()

# A scratch project for layer_check_test.sh: the real boomerang_check_layer over two
# interface libraries, one layer folder each. -DBREAK=ON makes the bottom layer link
# the layer above it (through a private link, which static libraries pass on as
# $<LINK_ONLY:...>), which the check must refuse.
cmake_minimum_required(VERSION 3.22)
project(layer_check LANGUAGES NONE)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../../cmake/BoomerangTargets.cmake)
option(BREAK "make the bottom layer link the layer above it" OFF)
add_subdirectory(bottom)
add_subdirectory(top)
boomerang_check_layer(bottom ALLOW "^boomerang_bottom$")
boomerang_check_layer(top ALLOW "^boomerang_bottom$" "^boomerang_top$")

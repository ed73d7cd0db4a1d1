# render/: the GL-free scene and camera model, ground worlds, and the headless EGL
# renderer (OpenGL ES 3). Links msgs, rng, OpenCV, Eigen, EGL and GLESv2; never physics or nav.
if(NOT BOOMERANG_WITH_EGL)
  message(STATUS "boomerang: BOOMERANG_WITH_EGL=OFF, the renderer (boomerang_render) is not built")
  return()
endif()

find_package(OpenGL REQUIRED COMPONENTS EGL)
find_path(BOOMERANG_GLES3_INCLUDE_DIR GLES3/gl3.h REQUIRED)
find_library(BOOMERANG_GLESV2_LIBRARY NAMES GLESv2 REQUIRED)

boomerang_library(boomerang_render
  SOURCES
    bare_quad.cpp
    camera_model.cpp
    data_path.cpp
    egl_context.cpp
    generated_world.cpp
    generated_world_shader.cpp
    gl_program.cpp
    gl_textures.cpp
    ground_shaders.cpp
    image_pyramid.cpp
    input_error.cpp
    orthophoto.cpp
    renderer.cpp
    scene.cpp
    world.cpp
    world_file.cpp
  LINKS boomerang_base Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE_LINKS OpenGL::EGL ${BOOMERANG_GLESV2_LIBRARY})
target_include_directories(boomerang_render SYSTEM PRIVATE ${BOOMERANG_GLES3_INCLUDE_DIR})
# The generated world's shader, kept as GLSL and compiled in as a string.
boomerang_embed_text(boomerang_render shaders/generated_world.glsl boomerang::render kGeneratedWorldGlsl)
# Where the data search path starts (<repo>/../shared/data, <repo>/data).
target_compile_definitions(boomerang_render PRIVATE BOOMERANG_REPO_DIR="${PROJECT_SOURCE_DIR}")

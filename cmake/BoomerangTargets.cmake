# Flags every boomerang target gets. Determinism: no fast-math, no FMA contraction,
# so the same source gives the same floating-point results on every x86-64 machine.
function(boomerang_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wno-unused-parameter
    -ffp-contract=off -fno-fast-math)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# boomerang_library(NAME SOURCES ... LINKS ...): one library per module.
function(boomerang_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  boomerang_target_defaults(${name})
  target_link_libraries(${name} PUBLIC ${ARG_LINKS} PRIVATE ${ARG_PRIVATE_LINKS})
endfunction()

# boomerang_test(NAME SOURCES ... LINKS ...): a Catch2 executable, its cases discovered by
# CTest. A case that prints the marker of tests/support/skip.h (it ran nothing: no data
# pack, no golden for this backend) counts as skipped, not passed. `--warn NoTests`: a
# CTest entry that matches no case (a name CMake split at a ';') fails instead of passing.
function(boomerang_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  boomerang_target_defaults(${name})
  target_link_libraries(${name} PRIVATE boomerang_catch_main ${ARG_LINKS})
  target_compile_definitions(${name} PRIVATE BOOMERANG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS "${ARG_LABELS}" SKIP_REGULAR_EXPRESSION "BOOMERANG_SKIPPED: ")
endfunction()

# The targets defined in `dir` and every folder below it.
function(boomerang_targets_in dir out_var)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    boomerang_targets_in(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out_var} ${targets} PARENT_SCOPE)
endfunction()

# boomerang_check_layer(DIR ALLOW regex...): fails the configure step if a target defined
# under DIR links, directly or through its dependencies, a target of the project
# (boomerang_*) whose name matches none of the ALLOW regexes. Links outside the project
# (Eigen, OpenCV, yaml-cpp) are not the layering's business. docs/architecture.md draws
# the layers this keeps.
function(boomerang_check_layer dir)
  cmake_parse_arguments(ARG "" "" "ALLOW" ${ARGN})
  boomerang_targets_in(${dir} targets)
  foreach(target ${targets})
    set(queue ${target})
    set(seen "")
    while(queue)
      list(POP_FRONT queue current)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" current "${current}")
      if(current IN_LIST seen OR NOT TARGET ${current})
        continue()
      endif()
      list(APPEND seen ${current})
      if(current MATCHES "^boomerang_")
        set(allowed FALSE)
        foreach(pattern ${ARG_ALLOW})
          if(current MATCHES "${pattern}")
            set(allowed TRUE)
          endif()
        endforeach()
        if(NOT allowed)
          message(FATAL_ERROR "layering: ${target} (${dir}) links ${current}, which its layer may not see "
                              "(allowed: ${ARG_ALLOW}; docs/architecture.md)")
        endif()
      endif()
      get_target_property(libs ${current} INTERFACE_LINK_LIBRARIES)
      if(libs)
        list(APPEND queue ${libs})
      endif()
    endwhile()
  endforeach()
endfunction()

# boomerang_embed_text(TARGET INPUT NAMESPACE SYMBOL): compiles the text file INPUT (relative
# to the calling folder) into TARGET as `const char* const NAMESPACE::SYMBOL`, regenerated
# when the file changes: a shader lives in a .glsl file of its own, not in a C++ string.
function(boomerang_embed_text target input namespace symbol)
  get_filename_component(name ${input} NAME_WE)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${name}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${input} -DOUTPUT=${output}
            -DNAMESPACE=${namespace} -DSYMBOL=${symbol} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${input} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${input}")
  target_sources(${target} PRIVATE ${output})
endfunction()

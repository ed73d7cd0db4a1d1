add_subdirectory(calibration)
add_subdirectory(detector_bench)
# The Monte Carlo trials (their report links the renderer).
if(BOOMERANG_WITH_EGL)
  add_subdirectory(trials)
endif()

# The house style (.clang-format) on every source.
add_test(NAME source_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(source_format PROPERTIES LABELS tools SKIP_REGULAR_EXPRESSION "BOOMERANG_SKIPPED: ")

# docs/parameters.md against the parameter lists (`boomerang params`).
add_test(NAME params_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/params_doc_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
set_tests_properties(params_doc PROPERTIES LABELS tools)

# The command line, end to end: exit codes, messages, files, determinism.
add_test(NAME cli_contract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES LABELS tools)
if(BOOMERANG_WITH_EGL)
  add_test(NAME map_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/map_file_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
  set_tests_properties(map_files PROPERTIES LABELS tools)
endif()

# `boomerang bench-detectors` end to end (renders: EGL only).
if(BOOMERANG_WITH_EGL)
  add_test(NAME bench_detectors_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_detectors_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_detectors_cli PROPERTIES LABELS tools)
endif()

# `boomerang trials`: jobs, shards, MPI, kill and resume, replay, bad input; and flat memory.
if(BOOMERANG_WITH_EGL)
  add_test(NAME trials_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trials_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
  add_test(NAME trials_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trials_memory_test.sh $<TARGET_FILE:boomerang> ${PROJECT_SOURCE_DIR})
  set_tests_properties(trials_cli trials_memory PROPERTIES LABELS "tools;trials")
endif()

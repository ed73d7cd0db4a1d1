# nav/estimation tests: synthetic sensors from known trajectories (seeded boomerang::Rng).
boomerang_test(estimation_tests
  SOURCES sensor_sim.cpp isa_test.cpp baro_height_test.cpp state_history_test.cpp eskf_test.cpp
          estimator_test.cpp eskf_alloc_test.cpp
  LINKS boomerang_nav_estimation boomerang_base
  LABELS nav)

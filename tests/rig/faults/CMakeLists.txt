boomerang_test(rig_fault_tests
  SOURCES fault_injector_test.cpp
  LINKS boomerang_rig
  LABELS rig)

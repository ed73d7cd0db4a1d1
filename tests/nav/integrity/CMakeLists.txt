boomerang_test(integrity_tests
  SOURCES nav_health_test.cpp motor_monitor_test.cpp
  LINKS boomerang_nav_integrity
  LABELS nav)

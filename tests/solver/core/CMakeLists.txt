ballast_add_test(solver_core_law_test SOURCES law_registry_test.cpp hertz_mindlin_test.cpp
  LIBS ballast_solver)

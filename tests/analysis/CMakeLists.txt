ballast_add_test(analysis_tests
  SOURCES
    dtw_test.cpp
  LIBS ballast_analysis)

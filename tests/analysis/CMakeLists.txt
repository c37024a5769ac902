ballast_add_test(analysis_tests
  SOURCES
    comparison_test.cpp
    dtw_test.cpp
    medians_test.cpp
    metrics_test.cpp
  LIBS ballast_analysis)

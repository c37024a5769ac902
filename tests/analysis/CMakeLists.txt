ballast_add_test(analysis_tests
  SOURCES
    comparison_test.cpp
    dtw_test.cpp
    medians_test.cpp
    metrics_test.cpp
  LIBS ballast_analysis)

ballast_add_test(analysis_cli_tests SOURCES analyse_cli_test.cpp LIBS ballast_common nlohmann_json::nlohmann_json)
target_compile_definitions(analysis_cli_tests PRIVATE ANALYSE_EXE="$<TARGET_FILE:analyse>")
add_dependencies(analysis_cli_tests analyse)

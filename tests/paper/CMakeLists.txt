ballast_add_test(paper_tests
  SOURCES figure_test.cpp report_test.cpp table_test.cpp
  LIBS ballast_paper)

# The whole workflow at the quick profile: minutes, so it carries the label "long".
ballast_add_test(paper_workflow_tests SOURCES workflow_test.cpp LIBS nlohmann_json::nlohmann_json LABELS long TIMEOUT 3600)
target_compile_definitions(paper_workflow_tests PRIVATE BALLAST_BINARY_DIR="${CMAKE_BINARY_DIR}")

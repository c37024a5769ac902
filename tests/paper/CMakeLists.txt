ballast_add_test(paper_tests
  SOURCES figure_test.cpp report_test.cpp table_test.cpp
  LIBS ballast_paper)

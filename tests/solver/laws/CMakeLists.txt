# Contact-law tests: closed forms and worked numbers (shared/research/contact-laws.md §2.4, §2.7),
# parameter validation, and YADE 2023.02a single-contact oracle histories (data/).
add_library(ballast_yade_oracle STATIC yade_oracle.cpp)
target_include_directories(ballast_yade_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ballast_yade_oracle PUBLIC ballast_solver GTest::gtest PRIVATE ballast_warnings)
target_compile_definitions(ballast_yade_oracle PRIVATE BALLAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ballast_add_test(cdm_law_test
  SOURCES cdm_closed_forms_test.cpp cdm_tangential_test.cpp cdm_validation_test.cpp
          cdm_regression_test.cpp cdm_yade_oracle_test.cpp
  LIBS ballast_yade_oracle ballast_solver)

ballast_add_test(hm_law_oracle_test
  SOURCES hm_yade_oracle_test.cpp
  LIBS ballast_yade_oracle ballast_solver)

ballast_add_test(force_loop_oracle_test
  SOURCES force_loop_oracle_test.cpp
  LIBS ballast_yade_oracle ballast_solver)

ballast_add_test(engine_oracle_test
  SOURCES engine_oracle_test.cpp
  LIBS ballast_yade_oracle ballast_solver)

ballast_add_test(contact_lanes_test
  SOURCES lanes_test.cpp
  LIBS ballast_solver)

# Test protocols: unit tests of the servo, programme and plans; whole tests on tiny and quick
# specimens (scenes.h): the servo's tolerances, containment, channels, trends, rate halving, and
# resume after a kill.
add_library(ballast_test_scenes STATIC scenes.cpp)
target_include_directories(ballast_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ballast_test_scenes PUBLIC ballast_solver ballast_geometry PRIVATE ballast_warnings)
target_compile_definitions(ballast_test_scenes PRIVATE BALLAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ballast_add_test(protocols_unit_test
  SOURCES load_programme_test.cpp force_servo_test.cpp test_plan_test.cpp
  LIBS ballast_solver)
ballast_add_test(protocols_tiny_test
  SOURCES test_rig_test.cpp tiny_tests.cpp
  LIBS ballast_test_scenes)
ballast_add_test(protocols_resume_test SOURCES resume_test.cpp LIBS ballast_test_scenes)
target_compile_definitions(protocols_resume_test PRIVATE RUN_PROTOCOL="$<TARGET_FILE:run-protocol>")
add_dependencies(protocols_resume_test run-protocol)
ballast_add_test(protocols_trends_test SOURCES trends_test.cpp LIBS ballast_test_scenes ballast_analysis)
ballast_add_test(protocols_quick_scale_test SOURCES quick_scale_test.cpp LIBS ballast_test_scenes ballast_analysis
  LABELS long TIMEOUT 7200)

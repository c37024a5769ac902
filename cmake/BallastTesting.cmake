# ballast_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>] [TIMEOUT <s>])
# One GoogleTest executable; each TEST() becomes a ctest case. Label "long" marks physics checks
# that are kept out of the default suite (run them with scripts/test --long). Each test process
# gets a temporary folder of its own, removed at its end (tests/support/scratch_environment.cpp).
function(ballast_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT TARGET ballast_test_scratch)
    add_library(ballast_test_scratch OBJECT ${PROJECT_SOURCE_DIR}/tests/support/scratch_environment.cpp)
    target_link_libraries(ballast_test_scratch PRIVATE GTest::gtest ballast_warnings)
  endif()
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:ballast_test_scratch>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ballast_warnings)
  target_compile_definitions(${name} PRIVATE
    BALLAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    BALLAST_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

add_library(ballast_data_testing STATIC support/direct_metrics.cpp support/loopback_server.cpp surrogate_fixture.cpp)
target_include_directories(ballast_data_testing PUBLIC support ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ballast_data_testing PUBLIC ballast_data Threads::Threads PRIVATE ballast_warnings)
target_compile_definitions(ballast_data_testing PRIVATE BALLAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ballast_add_test(DataSurrogateTests SOURCES test_surrogate.cpp test_bundled_surrogate.cpp LIBS ballast_data_testing)
ballast_add_test(DataFetcherTests SOURCES test_fetcher.cpp test_source.cpp LIBS ballast_data_testing)
ballast_add_test(DataUnitTests
  SOURCES test_md5.cpp test_text_table.cpp test_manifest.cpp test_parse_recording.cpp test_zenodo_record.cpp
  LIBS ballast_data_testing)
# Acceptance: the surrogate through the project's own post-processing. analysis/ is added after
# data/, so test for its directory; the target name resolves at generate time.
if(EXISTS ${CMAKE_SOURCE_DIR}/analysis/CMakeLists.txt)
  ballast_add_test(DataSurrogateAnalysedTests SOURCES test_surrogate_analysed.cpp LIBS ballast_data_testing ballast_analysis)
endif()
ballast_add_test(DataCliTests SOURCES test_cli.cpp LIBS ballast_common)
target_compile_definitions(DataCliTests PRIVATE MAKE_SURROGATE="$<TARGET_FILE:make-surrogate>"
  PARSE_RECORDINGS="$<TARGET_FILE:parse-recordings>" ZENODO_FETCH="$<TARGET_FILE:zenodo-fetch>")
add_dependencies(DataCliTests make-surrogate parse-recordings zenodo-fetch)

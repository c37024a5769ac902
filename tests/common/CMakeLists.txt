ballast_add_test(common_tests
  SOURCES config_test.cpp recording_test.cpp check_config_cli_test.cpp atomic_file_test.cpp
  LIBS ballast_common)
target_include_directories(common_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(common_tests PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(common_tests PRIVATE CHECK_CONFIG_EXE="$<TARGET_FILE:check-config>")
add_dependencies(common_tests check-config)

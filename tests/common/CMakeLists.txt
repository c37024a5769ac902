ballast_add_test(common_tests
  SOURCES config_test.cpp recording_test.cpp
  LIBS ballast_common)
target_include_directories(common_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(common_tests PRIVATE ${HDF5_C_LIBRARIES})

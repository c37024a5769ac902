if(NOT TARGET ballast_geometry)
  return()
endif()
ballast_add_test(geometry_tests
  SOURCES clump_template_test.cpp shape_descriptors_test.cpp clump_count_test.cpp seeded_random_test.cpp
          loose_cloud_test.cpp configured_clump_test.cpp
  LIBS ballast_geometry GTest::gmock)
if(TARGET clump-template)
  ballast_add_test(geometry_cli_tests SOURCES clump_template_cli_test.cpp LIBS GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_definitions(geometry_cli_tests PRIVATE CLUMP_TEMPLATE_PROGRAM="$<TARGET_FILE:clump-template>")
  add_dependencies(geometry_cli_tests clump-template)
endif()

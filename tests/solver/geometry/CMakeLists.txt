if(NOT TARGET ballast_geometry)
  return()
endif()
ballast_add_test(geometry_tests
  SOURCES clump_template_test.cpp shape_descriptors_test.cpp clump_count_test.cpp seeded_random_test.cpp
          loose_cloud_test.cpp configured_clump_test.cpp
  LIBS ballast_geometry GTest::gmock)

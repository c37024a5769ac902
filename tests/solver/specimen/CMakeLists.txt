if(NOT TARGET ballast_geometry)
  return()
endif()
ballast_add_test(specimen_tests
  SOURCES porosity_test.cpp cyclic_plate_test.cpp make_specimen_test.cpp
  LIBS ballast_solver ballast_geometry)

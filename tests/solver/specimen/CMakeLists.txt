if(NOT TARGET ballast_geometry)
  return()
endif()
ballast_add_test(specimen_tests
  SOURCES porosity_test.cpp cyclic_plate_test.cpp settle_test.cpp make_specimen_test.cpp
  LIBS ballast_solver ballast_geometry)
# Two quick-profile specimens: about 40 s of processor time each.
ballast_add_test(specimen_quick_tests
  SOURCES quick_specimen_test.cpp
  LIBS ballast_solver ballast_geometry
  LABELS long TIMEOUT 1200)

# The DEM engine. Every .cpp under src/ belongs to the library, so a new contact law or mechanism is
# one file plus its registration line, with no build-file edit.
file(GLOB_RECURSE BALLAST_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER BALLAST_SOLVER_SOURCES EXCLUDE REGEX "/src/geometry/")
if(NOT BALLAST_SOLVER_SOURCES)
  return()
endif()
add_library(ballast_solver_archive STATIC ${BALLAST_SOLVER_SOURCES})
target_include_directories(ballast_solver_archive PUBLIC include PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ballast_solver_archive PUBLIC ballast_common Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE ${HDF5_C_LIBRARIES} ballast_warnings)
# The contact and integration loops are the run time of every simulation; built for this machine's
# vector units (AVX-512 here) they run faster. Off for binaries that must run elsewhere. No fused
# multiply-add contraction: it rounds differently from YADE's (and the portable) build, and flags
# that sit on a threshold (yielding at sigma_max in the YADE oracle cases) then fall the other way
# on machines with FMA. Without it the native build gives the portable build's numbers.
option(BALLAST_SOLVER_NATIVE "Build the DEM engine for the build machine's CPU (-march=native)" ON)
if(BALLAST_SOLVER_NATIVE)
  target_compile_options(ballast_solver_archive PRIVATE -march=native -ffp-contract=off)
endif()
# Laws register themselves from static initialisers in files nothing else references; a plain
# archive would let the linker drop them, so every consumer links the archive whole.
add_library(ballast_solver INTERFACE)
target_link_libraries(ballast_solver INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ballast_solver_archive>")

# Clump templates checked with CGAL: kept apart so CGAL's heavy headers compile once, here only.
file(GLOB BALLAST_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/*.cpp)
if(BALLAST_GEOMETRY_SOURCES)
  add_library(ballast_geometry ${BALLAST_GEOMETRY_SOURCES})
  target_include_directories(ballast_geometry PUBLIC include)
  target_link_libraries(ballast_geometry PUBLIC ballast_common Eigen3::Eigen PRIVATE CGAL::CGAL ballast_warnings)
endif()

# Command-line programs: one file each under apps/.
file(GLOB BALLAST_SOLVER_APPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(app ${BALLAST_SOLVER_APPS})
  get_filename_component(app_name ${app} NAME_WE)
  add_executable(${app_name} ${app})
  target_link_libraries(${app_name} PRIVATE ballast_solver CLI11::CLI11 ballast_warnings)
  if(TARGET ballast_geometry)
    target_link_libraries(${app_name} PRIVATE ballast_geometry)
  endif()
endforeach()

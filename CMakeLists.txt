cmake_minimum_required(VERSION 3.25)
project(ballast_dem VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the DEM hot loops are useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(BALLAST_WERROR "Treat warnings as errors" OFF)
option(BALLAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_library(ballast_warnings INTERFACE)
target_compile_options(ballast_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${BALLAST_WERROR}>:-Werror>)
if(BALLAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package; scripts/setup installs what is missing.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
# The diagnosis's runners read and write HDF5 files side by side on threads of their own.
include(CheckSymbolExists)
set(CMAKE_REQUIRED_INCLUDES ${HDF5_INCLUDE_DIRS})
check_symbol_exists(H5_HAVE_THREADSAFE "H5pubconf.h" BALLAST_HDF5_THREADSAFE)
unset(CMAKE_REQUIRED_INCLUDES)
if(NOT BALLAST_HDF5_THREADSAFE)
  message(FATAL_ERROR "HDF5 in ${HDF5_INCLUDE_DIRS} is not built thread-safe (H5_HAVE_THREADSAFE); Debian's libhdf5-dev is")
endif()
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(CURL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)

include(GoogleTest)
enable_testing()
include(cmake/BallastTesting.cmake)

# The git commit becomes part of every result's provenance.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE BALLAST_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT BALLAST_GIT_VERSION)
  set(BALLAST_GIT_VERSION "unknown")
endif()

# Modules, in dependency order. Each has its tests under tests/<module>.
foreach(module common pipeline data analysis solver paper)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
    add_subdirectory(tests/${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Shared by every ballast-specific module: the results schema (HDF5 recordings), the study
# configuration, atomic file output and the code version for provenance.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(ballast_common
  src/atomic_file.cpp
  src/config.cpp
  src/recording.cpp
  src/recording_csv.cpp
  src/recording_hdf5.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(ballast_common PUBLIC include PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ballast_common PUBLIC nlohmann_json::nlohmann_json PRIVATE ${HDF5_C_LIBRARIES} ballast_warnings)

add_executable(check-config apps/check_config.cpp)
target_link_libraries(check-config PRIVATE ballast_common CLI11::CLI11 ballast_warnings)
add_executable(recording-to-csv apps/recording_to_csv.cpp)
target_link_libraries(recording-to-csv PRIVATE ballast_common CLI11::CLI11 ballast_warnings)
add_executable(select-recordings apps/select_recordings.cpp)
target_link_libraries(select-recordings PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 ballast_warnings)

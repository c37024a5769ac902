# Post-processing: DTW, time-shifted medians, shear medians and the paper's metrics (Sect. 2.1, 4).
add_library(ballast_analysis
  src/dtw.cpp
  src/fastdtw.cpp
  src/series_checks.cpp
  src/warping_window.cpp)
target_include_directories(ballast_analysis PUBLIC include)
target_link_libraries(ballast_analysis PUBLIC ballast_common PRIVATE ballast_warnings)

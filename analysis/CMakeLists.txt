# Post-processing: DTW, time-shifted medians, shear medians and the paper's metrics (Sect. 2.1, 4).
add_library(ballast_analysis
  src/alignment.cpp
  src/comparison.cpp
  src/compression_metrics.cpp
  src/dtw.cpp
  src/fastdtw.cpp
  src/grid_resample.cpp
  src/line_fit.cpp
  src/loading_cycles.cpp
  src/metrics_json.cpp
  src/recording_analysis.cpp
  src/recording_scale.cpp
  src/relative_error.cpp
  src/series_checks.cpp
  src/shear_median.cpp
  src/shear_metrics.cpp
  src/statistics.cpp
  src/time_shifted_median.cpp
  src/warping_window.cpp)
target_include_directories(ballast_analysis PUBLIC include)
target_link_libraries(ballast_analysis PUBLIC ballast_common nlohmann_json::nlohmann_json PRIVATE ballast_warnings)

add_executable(analyse
  apps/analyse.cpp
  apps/compare_command.cpp
  apps/compression_command.cpp
  apps/options.cpp
  apps/shear_command.cpp)
target_link_libraries(analyse PRIVATE ballast_analysis ballast_common CLI11::CLI11 ballast_warnings)

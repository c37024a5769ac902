# Recordings: the Zenodo fetcher, the tolerant text parser with its manifest, and the surrogate set.
add_library(ballast_data
  src/encoding.cpp
  src/error.cpp
  src/fetcher.cpp
  src/http.cpp
  src/manifest.cpp
  src/md5.cpp
  src/parse_recording.cpp
  src/progress.cpp
  src/random.cpp
  src/source.cpp
  src/surrogate_compression.cpp
  src/surrogate_set.cpp
  src/surrogate_shear.cpp
  src/surrogate_targets.cpp
  src/text_table.cpp
  src/units.cpp
  src/zenodo_record.cpp)
target_include_directories(ballast_data PUBLIC include)
target_link_libraries(ballast_data PUBLIC ballast_common nlohmann_json::nlohmann_json PRIVATE CURL::libcurl ballast_warnings)

foreach(app zenodo_fetch make_surrogate parse_recordings)
  string(REPLACE "_" "-" program ${app})
  add_executable(${program} apps/${app}.cpp)
  target_link_libraries(${program} PRIVATE ballast_data CLI11::CLI11 ballast_warnings)
endforeach()

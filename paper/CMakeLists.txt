# Tables, figures and the report, built from results and paper/reference.json.
file(GLOB BALLAST_PAPER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ballast_paper ${BALLAST_PAPER_SOURCES})
target_include_directories(ballast_paper PUBLIC include)
target_link_libraries(ballast_paper PUBLIC ballast_common PRIVATE ballast_warnings)

file(GLOB BALLAST_PAPER_APPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(app ${BALLAST_PAPER_APPS})
  get_filename_component(app_name ${app} NAME_WE)
  string(REPLACE "_" "-" app_name ${app_name})
  add_executable(${app_name} ${app})
  target_link_libraries(${app_name} PRIVATE ballast_paper CLI11::CLI11 ballast_warnings)
endforeach()

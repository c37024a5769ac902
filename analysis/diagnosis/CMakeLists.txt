# The discrepancy diagnosis (issue 11), kept apart from ballast_analysis's explicit source list:
#   ballast_diagnosis      features, residuals, attribution, words, Nelder-Mead (no solver);
#   ballast_diagnosis_sim  forward runs of model variants, concealed data, scoring (needs the solver,
#                          which is defined after analysis/: target names resolve at generate time).
# Programs: diagnose, make-concealed, blind-benchmark (apps/).
file(GLOB BALLAST_DIAGNOSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../src/diagnosis/*.cpp)
add_library(ballast_diagnosis STATIC ${BALLAST_DIAGNOSIS_SOURCES})
target_include_directories(ballast_diagnosis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(ballast_diagnosis PUBLIC ballast_analysis ballast_common PRIVATE ballast_warnings)

file(GLOB BALLAST_DIAGNOSIS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../src/diagnosis/simulation/*.cpp)
add_library(ballast_diagnosis_sim STATIC ${BALLAST_DIAGNOSIS_SIM_SOURCES})
target_include_directories(ballast_diagnosis_sim PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ballast_diagnosis_sim PUBLIC ballast_diagnosis ballast_solver ballast_geometry PRIVATE ballast_warnings)

file(GLOB BALLAST_DIAGNOSIS_APPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(app ${BALLAST_DIAGNOSIS_APPS})
  get_filename_component(app_name ${app} NAME_WE)
  add_executable(${app_name} ${app})
  target_link_libraries(${app_name} PRIVATE ballast_diagnosis_sim CLI11::CLI11 ballast_warnings)
endforeach()

# Solver tests, one sub-folder per area so that parallel work does not share a build file.
foreach(part core laws geometry specimen protocols diagnosis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

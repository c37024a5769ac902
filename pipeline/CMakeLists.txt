# The task runner: a generic workflow engine (knows files, patterns and commands, not ballast).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

file(GLOB FLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ballast_flow ${FLOW_SOURCES})
target_include_directories(ballast_flow PUBLIC include)
target_link_libraries(ballast_flow PUBLIC nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto ballast_warnings)
# Only provenance.cpp takes the version: a new commit then recompiles one file, not the library.
set_property(SOURCE src/provenance.cpp APPEND PROPERTY COMPILE_DEFINITIONS "FLOW_VERSION=\"${BALLAST_GIT_VERSION}\"")

add_executable(flow tools/flow.cpp)
target_link_libraries(flow PRIVATE ballast_flow CLI11::CLI11 ballast_warnings)
target_compile_definitions(flow PRIVATE FLOW_VERSION_TEXT="${BALLAST_GIT_VERSION}")
set_target_properties(flow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

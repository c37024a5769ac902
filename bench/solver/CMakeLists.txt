# dem-bench: the engine's speed on the paper's dense packing, beside YADE and LIGGGHTS on the same
# packing and time step (run by the same program when they are installed).
add_executable(dem-bench dem_bench.cpp packing.cpp other_engines.cpp peer_process.cpp)
target_link_libraries(dem-bench PRIVATE ballast_solver ballast_geometry ballast_analysis CLI11::CLI11 ballast_warnings)
target_compile_definitions(dem-bench PRIVATE BALLAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# clump-order-bench: the same clumps in layer order and in order of x, timed in turn.
add_executable(clump-order-bench clump_order_bench.cpp)
target_link_libraries(clump-order-bench PRIVATE ballast_solver ballast_analysis CLI11::CLI11 ballast_warnings)

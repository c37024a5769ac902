# `cmake --build build/release --target bench_flow_vs_snakemake` runs the side-by-side benchmark.
add_custom_target(bench_flow_vs_snakemake
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flow_vs_snakemake.sh $<TARGET_FILE:flow>
  DEPENDS flow
  USES_TERMINAL
  COMMENT "flow vs Snakemake on a generated 10,000-job workflow")

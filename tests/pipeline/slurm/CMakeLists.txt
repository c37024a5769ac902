# SLURM executor: unit tests against a scripted SLURM, and an integration test against a real
# single-node cluster on loopback (scripts/slurm/start), which needs root.
ballast_add_test(flow_slurm_unit_test
  SOURCES slurm_parse_test.cpp slurm_options_test.cpp slurm_executor_test.cpp
  LIBS ballast_flow TIMEOUT 60)
ballast_add_test(flow_slurm_cluster_test
  SOURCES slurm_cluster_test.cpp ../flow_process.cpp
  LIBS ballast_flow TIMEOUT 240)
target_compile_definitions(flow_slurm_cluster_test PRIVATE FLOW_EXE="$<TARGET_FILE:flow>")
add_dependencies(flow_slurm_cluster_test flow)

# SLURM executor: unit tests against a scripted SLURM, and an integration test against a real
# single-node cluster on loopback (scripts/slurm/start), which needs root.
ballast_add_test(flow_slurm_unit_test
  SOURCES slurm_parse_test.cpp slurm_options_test.cpp slurm_executor_test.cpp
  LIBS ballast_flow TIMEOUT 60)

# Unit tests run in memory (MemoryDisk); end-to-end tests drive the `flow` program in temporary
# directories.
ballast_add_test(flow_unit_test
  SOURCES pattern_test.cpp eval_test.cpp parser_test.cpp config_test.cpp graph_test.cpp journal_test.cpp
          plan_test.cpp memory_disk.cpp
  LIBS ballast_flow)
ballast_add_test(flow_e2e_test SOURCES e2e_test.cpp flow_process.cpp LIBS ballast_flow TIMEOUT 120)
target_compile_definitions(flow_e2e_test PRIVATE FLOW_EXE="$<TARGET_FILE:flow>")
add_dependencies(flow_e2e_test flow)
add_subdirectory(slurm)

ballast_add_test(solver_core_law_test SOURCES law_registry_test.cpp hertz_mindlin_test.cpp rolling_resistance_test.cpp
  LIBS ballast_solver)
ballast_add_test(solver_core_body_test SOURCES rigid_shape_test.cpp free_rotation_test.cpp
  LIBS ballast_solver)
ballast_add_test(solver_core_impact_test SOURCES chung_ooi_test.cpp LIBS ballast_solver)
ballast_add_test(solver_core_scene_test SOURCES determinism_test.cpp incline_test.cpp walls_test.cpp
  snapshot_test.cpp tilt_seat_test.cpp LIBS ballast_solver)
ballast_add_test(solver_core_neighbour_test SOURCES neighbour_search_test.cpp share_balance_test.cpp LIBS ballast_solver)
ballast_add_test(solver_core_cli_test SOURCES dem_run_test.cpp LIBS ballast_common)
target_compile_definitions(solver_core_cli_test PRIVATE DEM_RUN="$<TARGET_FILE:dem-run>")
add_dependencies(solver_core_cli_test dem-run)
# Uses the YADE single-contact histories and their reader from tests/solver/laws.
ballast_add_test(solver_core_yade_oracle_test SOURCES hm_engine_oracle_test.cpp LIBS ballast_yade_oracle ballast_solver)

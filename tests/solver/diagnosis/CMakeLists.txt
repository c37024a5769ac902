# Diagnosis tests (issue 11). analysis/diagnosis/ defines the libraries; until analysis/CMakeLists.txt
# adds it, it is added from here (after the solver, whose targets it links).
if(NOT TARGET ballast_diagnosis)
  add_subdirectory(${PROJECT_SOURCE_DIR}/analysis/diagnosis ${PROJECT_BINARY_DIR}/analysis/diagnosis)
endif()
ballast_add_test(diagnosis_units_test SOURCES features_test.cpp residuals_test.cpp attribution_test.cpp
  line_minimum_test.cpp coordinate_descent_test.cpp monotone_root_test.cpp held_out_test.cpp summary_check_test.cpp
  LIBS ballast_diagnosis)
ballast_add_test(diagnosis_mechanisms_test SOURCES mechanisms_test.cpp creep_test.cpp abrasion_test.cpp LIBS ballast_solver)
# The reduced blind benchmark, in the default suite as issue 11 asks: 26 DEM tests on the tiny box, about
# two minutes on an idle 2-core machine, more under load.
ballast_add_test(diagnosis_blind_test SOURCES blind_benchmark_test.cpp LIBS ballast_diagnosis_sim TIMEOUT 3600)
# A parallel batch of forward runs against one run at a time, concealed cases made side by side
# against one at a time, runs that stop and further refits, on the tiny box: about a minute.
ballast_add_test(diagnosis_runner_test SOURCES variant_runner_test.cpp concealed_test.cpp stopped_runs_test.cpp further_refits_test.cpp
  held_out_refit_test.cpp partner_refit_test.cpp start_fit_test.cpp LIBS ballast_diagnosis_sim)
# The blind benchmark's scorer on hand-made diagnoses and residuals, and its checks of the cases before any simulation.
# And the programs' study options.
ballast_add_test(diagnosis_score_test SOURCES score_test.cpp truth_check_test.cpp blind_cases_test.cpp study_options_test.cpp
  LIBS ballast_diagnosis_sim CLI11::CLI11)
# The Hertz-Mindlin set refitted with contact yielding and its partners on recordings of the CDM set:
# some 100 CDM runs on the tiny box, about four minutes.
ballast_add_test(diagnosis_partners_long_test SOURCES partner_refit_long_test.cpp LIBS ballast_diagnosis_sim
  LABELS long TIMEOUT 1800)

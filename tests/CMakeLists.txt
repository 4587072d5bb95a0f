find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library, so a change rebuilds and reruns only what it touches.
add_executable(engine_tests
  engine/accurate_estimator_test.cc
  engine/achromatic_fitness_test.cc
  engine/camera_test.cc
  engine/continuous_fitness_test.cc
  engine/feature_pose_test.cc
  engine/fitness_test.cc
  engine/genetic_algorithm_test.cc
  engine/hue_test.cc
  engine/model_contour_test.cc
  engine/model_grid_test.cc
  engine/json_formats_test.cc
  engine/photo_model_test.cc
  engine/peer_optimizers_test.cc
  engine/pose_test.cc
  engine/pose_tracker_test.cc
  engine/rng_test.cc
  engine/scan_test.cc
  engine/sheet_value_test.cc
  engine/tracking_detection_test.cc
  engine/truth_frame_test.cc
  engine/undistortion_test.cc
)
target_link_libraries(engine_tests PRIVATE photomodel_engine photomodel_warnings GTest::gtest_main)
target_compile_definitions(engine_tests PRIVATE PHOTOMODEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)

add_executable(datasets_tests
  datasets/camera_model_test.cc
  datasets/colorimetry_test.cc
  datasets/dataset_test.cc
  datasets/bayer_mosaic_test.cc
  datasets/image_io_test.cc
  datasets/lab_twin_test.cc
  datasets/stereo_simulator_test.cc
)
target_link_libraries(datasets_tests PRIVATE photomodel_datasets photomodel_warnings GTest::gtest_main)
gtest_discover_tests(datasets_tests DISCOVERY_TIMEOUT 60)

# photomodel simulate / dataset end to end.
add_test(NAME datasets_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/datasets_cli_test.sh $<TARGET_FILE:photomodel>)

# The CLI end to end: exit codes and messages on good and bad input.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:photomodel>
         ${CMAKE_SOURCE_DIR})

# Lens distortion through the CLI: rig-import (8 coefficients, the real sample), render, fitness, estimate, run.
add_test(NAME distortion_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/distortion_cli_test.sh
         $<TARGET_FILE:photomodel> ${CMAKE_SOURCE_DIR})

add_executable(hw_tests
  hw/stereo_calibration_test.cc
  hw/stereo_capture_test.cc
  hw/hand_eye_test.cc
  hw/arcnet_packet_test.cc
  hw/capture_session_test.cc
  hw/live_experiment_source_test.cc
  hw/pa10_arm_test.cc
  hw/joint_trajectory_test.cc
  hw/pa10_inverse_kinematics_test.cc
  hw/pa10_kinematics_test.cc
  hw/real_calibration_chain_test.cc
)
target_link_libraries(hw_tests PRIVATE photomodel_hw photomodel_warnings GTest::gtest_main)
target_compile_definitions(hw_tests PRIVATE PHOTOMODEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(hw_tests DISCOVERY_TIMEOUT 60)
add_test(NAME hw_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hw/hw_cli_test.sh $<TARGET_FILE:photomodel>
         ${CMAKE_SOURCE_DIR})
# Capture session -> dataset -> photomodel run; the same experiment from live cameras.
add_test(NAME hw_capture_run_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hw/capture_run_test.sh
         $<TARGET_FILE:photomodel> ${CMAKE_SOURCE_DIR})

# The batch runner (engine/batch): spec validation, expansion, results store, determinism, resume.
add_executable(batch_tests
  engine/batch/batch_runner_test.cc
  engine/batch/experiment_spec_test.cc
  engine/batch/results_store_test.cc
  engine/batch/run_directory_test.cc
  engine/batch/thread_pool_test.cc
  engine/batch/trial_expansion_test.cc
  engine/batch/trial_method_test.cc
  engine/batch/trial_record_test.cc
)
target_link_libraries(batch_tests PRIVATE photomodel_engine photomodel_warnings GTest::gtest_main)
gtest_discover_tests(batch_tests DISCOVERY_TIMEOUT 60)
add_test(NAME batch_kill_resume_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/engine/batch/kill_resume_test.sh $<TARGET_FILE:photomodel>)
add_test(NAME batch_slurm_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/engine/batch/slurm_test.sh $<TARGET_FILE:photomodel>)
set_tests_properties(batch_slurm_test PROPERTIES SKIP_RETURN_CODE 77)

# Reports: run directory reader, statistics, the full report of a synthetic run, comparison.
add_executable(reports_tests
  reports/bootstrap_test.cc
  reports/bop_export_test.cc
  reports/bop_metrics_test.cc
  reports/bop_toolkit_rules.cc
  reports/figures_test.cc
  reports/lab_twin_targets_test.cc
  reports/miss_attribution_test.cc
  reports/model_pose_errors_test.cc
  reports/paired_tests_test.cc
  reports/report_test.cc
  reports/run_comparison_test.cc
  reports/run_reader_test.cc
  reports/settings_ranking_test.cc
  reports/simulated_lab_test.cc
  reports/statistics_test.cc
  reports/synthetic_run.cc
)
target_link_libraries(reports_tests PRIVATE photomodel_reports photomodel_warnings GTest::gtest_main)
gtest_discover_tests(reports_tests DISCOVERY_TIMEOUT 60)
# photomodel export-bop's exit codes and files on a hand-made run directory.
add_test(NAME reports_export_bop_cli_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reports/export_bop_cli_test.sh $<TARGET_FILE:photomodel>)
# The CI gate on real runs of one small spec (issue 18): identical results under load with another
# --jobs -> exit 0; a weaker GA on the same dataset, trial ids and seeds -> exit 3.
foreach(mode same-results weaker-ga)
  add_test(NAME reports_compare_gate_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reports/compare_gate_test.sh $<TARGET_FILE:photomodel>
                   ${CMAKE_CURRENT_BINARY_DIR}/compare_gate_${mode} ${mode})
endforeach()
# The smoke run's report in headless Chromium: every image loaded, a screenshot in
# html_render/screenshot.png of the build tree; skipped (77) without chromium.
add_test(NAME reports_html_render_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reports/html_render_test.sh $<TARGET_FILE:photomodel>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/html_render)
set_tests_properties(reports_html_render_test PROPERTIES SKIP_RETURN_CODE 77)

# Every shipped spec (experiments/, bench/) validates against experiments/schema.json, and the schema
# refuses what the program refuses; skipped (77) without python3-jsonschema.
find_program(PHOTOMODEL_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PHOTOMODEL_SYSTEM_PYTHON)
  add_test(NAME experiments_schema_test
           COMMAND ${PHOTOMODEL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/experiments/schema_check.py ${CMAKE_SOURCE_DIR})
else()
  add_test(NAME experiments_schema_test COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(experiments_schema_test PROPERTIES SKIP_RETURN_CODE 77)

# The lab-twin analysis tools in bench/ (Python, standard library only) on hand-made inputs.
if(PHOTOMODEL_SYSTEM_PYTHON)
  add_test(NAME bench_tools_test
           COMMAND ${PHOTOMODEL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_tools_test.py ${CMAKE_SOURCE_DIR})
endif()

# The bad-input catalog (tests/bad_inputs/catalog.tsv): every case exits 2 with its message.
add_test(NAME bad_input_catalog COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_catalog.sh $<TARGET_FILE:photomodel>)

# Fault injection (tests/faults): kill -9 at 10 seeded random moments, a full disk, a read-only
# output directory, a second session on a run directory at 10 moments. The last two mount a tmpfs and report "skipped" (77) when not root.
foreach(fault kill_random full_disk read_only concurrent_sessions)
  add_test(NAME fault_${fault} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults/${fault}_test.sh $<TARGET_FILE:photomodel>)
  set_tests_properties(fault_${fault} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Fitting the simulated lab to a measured table (labfit/, docs/lab_fit.md): parameter sets, the CSV
# table, the held-out split, recovery of known parameters from a synthetic table, the preset.
add_executable(labfit_tests
  labfit/cell_split_test.cc
  labfit/fit_parameters_test.cc
  labfit/lab_fit_test.cc
  labfit/measured_table_test.cc
  labfit/table_distance_test.cc
)
target_link_libraries(labfit_tests PRIVATE photomodel_labfit photomodel_warnings GTest::gtest_main)
target_compile_definitions(labfit_tests PRIVATE PHOTOMODEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(labfit_tests DISCOVERY_TIMEOUT 60)
# photomodel fit-lab's bad inputs: exit 2 naming the file and field; --check on the shipped set.
add_test(NAME labfit_cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_lab_cli_test.sh $<TARGET_FILE:photomodel>
         ${CMAKE_SOURCE_DIR})

foreach(test_program engine_tests datasets_tests hw_tests batch_tests reports_tests labfit_tests)
  photomodel_precompile_test_headers(${test_program})
endforeach()

# Whole-program scenarios driven by shell scripts: the release suite runs them; the ASan suite
# (scripts/sanitizers.sh) leaves them out to keep CI within its time, as the code they reach is the
# GoogleTest suites' and the bad-input catalog's, which run under ASan (tests/README.md).
set_tests_properties(
  datasets_cli_tests cli_tests distortion_cli_tests hw_cli_tests hw_capture_run_test
  batch_kill_resume_test batch_slurm_test reports_export_bop_cli_test
  reports_compare_gate_same-results reports_compare_gate_weaker-ga reports_html_render_test
  experiments_schema_test fault_kill_random fault_full_disk fault_read_only
  fault_concurrent_sessions labfit_cli_test
  PROPERTIES LABELS integration)

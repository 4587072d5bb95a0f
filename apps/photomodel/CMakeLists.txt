add_executable(photomodel
  main.cc
  cli_args.cc
  cli_common.cc
  cmd_estimate.cc
  cmd_fitness.cc
  cmd_model.cc
  cmd_render.cc
  cmd_rig_import.cc
  cmd_simulate.cc
  cmd_dataset.cc
  cmd_report.cc
  cmd_scan.cc
  cmd_calibrate.cc
  cmd_capture_test.cc
  cmd_arm.cc
)
target_link_libraries(photomodel PRIVATE photomodel_engine photomodel_datasets photomodel_reports photomodel_hw photomodel_warnings)

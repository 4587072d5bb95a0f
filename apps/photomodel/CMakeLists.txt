# The command line is declared with CLI11 (Debian libcli11-dev, header-only): how a command is
# declared is in apps/photomodel/README.md.
find_package(CLI11 2 REQUIRED CONFIG)

add_executable(photomodel
  main.cc
  cli_app.cc
  cli_errors.cc
  cli_numbers.cc
  cli_options.cc
  cli_common.cc
  live_input.cc
  cmd_estimate.cc
  cmd_track.cc
  cmd_fitness.cc
  cmd_model.cc
  cmd_render.cc
  cmd_rig_import.cc
  cmd_simulate.cc
  cmd_dataset.cc
  cmd_report.cc
  cmd_export_bop.cc
  cmd_scan.cc
  cmd_calibrate.cc
  cmd_capture_test.cc
  cmd_arm.cc
  cmd_capture.cc
  cmd_merge.cc
  cmd_run.cc
  cmd_slurm.cc
  cmd_fit_lab.cc
)
target_link_libraries(photomodel PRIVATE CLI11::CLI11 photomodel_engine photomodel_datasets
                      photomodel_reports photomodel_labfit photomodel_hw photomodel_warnings)

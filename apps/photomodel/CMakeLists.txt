add_executable(photomodel
  main.cc
  cli_args.cc
  cli_common.cc
  cmd_estimate.cc
  cmd_fitness.cc
  cmd_model.cc
  cmd_render.cc
  cmd_rig_import.cc
  cmd_scan.cc
)
target_link_libraries(photomodel PRIVATE photomodel_engine photomodel_datasets photomodel_warnings)

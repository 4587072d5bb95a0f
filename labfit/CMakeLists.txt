# photomodel_labfit: fitting the simulated lab (datasets/) to a measured fitness table, with the
# paper's claims (reports/) on the prediction; pagmo's CMA-ES searches. docs/lab_fit.md.
find_package(pagmo REQUIRED)
add_library(photomodel_labfit
  cell_split.cc
  cmaes_search.cc
  fit_parameters.cc
  lab_evaluator.cc
  lab_fit.cc
  lab_fit_report.cc
  lab_preset.cc
  measured_table.cc
  table_distance.cc
)
target_link_libraries(photomodel_labfit
  PUBLIC photomodel_datasets photomodel_reports
  PRIVATE Pagmo::pagmo photomodel_warnings)

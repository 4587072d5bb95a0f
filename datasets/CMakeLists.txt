find_package(OpenImageIO REQUIRED)
add_library(photomodel_datasets
  image_io.cc
)
target_link_libraries(photomodel_datasets
  PUBLIC photomodel_engine OpenImageIO::OpenImageIO
  PRIVATE photomodel_warnings)

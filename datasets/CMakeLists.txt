find_package(OpenImageIO REQUIRED)
# zlib's crc32 for the PNG chunk check (png_structure.cc); OpenCV and OpenImageIO already need it.
find_package(ZLIB REQUIRED)
add_library(photomodel_datasets
  bayer_mosaic.cc
  camera_model.cc
  camera_sensitivity.cc
  cloth_spec.cc
  cloth_texture.cc
  colorimetry.cc
  contact_sheet.cc
  data_path.cc
  dataset_frame_source.cc
  dataset_manifest.cc
  dataset_writer.cc
  frame_source_factory.cc
  illuminant.cc
  image_io.cc
  jpeg_structure.cc
  lab_deformation.cc
  moving_sequence.cc
  natural_light.cc
  png_structure.cc
  reflectance_basis.cc
  simulated_frame_source.cc
  simulation_preset.cc
  simulation_settings.cc
  spectrum.cc
  stereo_simulator.cc
)
target_link_libraries(photomodel_datasets
  PUBLIC photomodel_engine OpenImageIO::OpenImageIO
  PRIVATE photomodel_warnings ZLIB::ZLIB)

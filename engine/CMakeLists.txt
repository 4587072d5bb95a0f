add_library(photomodel_engine
  camera.cc
  estimator.cc
  fitness.cc
  fitness_options.cc
  frame_source.cc
  hue.cc
  ideal_renderer.cc
  json_reader.cc
  opencv_calibration.cc
  optim/genetic_algorithm.cc
  optim/optimizer.cc
  optim/optimizer_factory.cc
  optim/random_search.cc
  optim/summary_json.cc
  photo_model.cc
  pose.cc
  pose_json.cc
  prepared_frame.cc
  rng.cc
  scan.cc
  stereo_rig.cc
  synthetic_scene.cc
)
target_include_directories(photomodel_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(photomodel_engine
  PUBLIC opencv_core opencv_imgproc opencv_calib3d Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE photomodel_warnings)

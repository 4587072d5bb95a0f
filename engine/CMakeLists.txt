add_library(photomodel_engine
  ${PHOTOMODEL_GIT_COMMIT_SOURCE}
  batch/batch_runner.cc
  batch/distributions.cc
  batch/experiment_spec.cc
  batch/manifest.cc
  batch/output_directory.cc
  batch/progress.cc
  batch/results_store.cc
  batch/run_cost.cc
  batch/run_directory.cc
  batch/run_lock.cc
  batch/run_models.cc
  batch/run_merge.cc
  batch/synthetic_frame_source.cc
  batch/thread_pool.cc
  batch/trial_method.cc
  batch/trial_expansion.cc
  batch/trial_record.cc
  accurate_estimator.cc
  camera.cc
  error.cc
  estimator.cc
  fitness.cc
  fitness_kernel.cc
  continuous_fitness_kernel.cc
  hue_kernel.cc
  feature_pose.cc
  fitness_options.cc
  frame_source.cc
  hue.cc
  input_file.cc
  ideal_renderer.cc
  json_reader.cc
  opencv_calibration.cc
  optim/coarse_to_fine.cc
  optim/genetic_algorithm.cc
  optim/local_refinement.cc
  optim/optimizer.cc
  optim/optimizer_factory.cc
  optim/pagmo_optimizer.cc
  optim/random_search.cc
  optim/summary_json.cc
  model_grid.cc
  photo_model.cc
  model_contour.cc
  sheet_value.cc
  pose.cc
  pose_tracker.cc
  tracking_detection.cc
  moving_cloth.cc
  pose_json.cc
  prepared_frame.cc
  rng.cc
  scan.cc
  stereo_rig.cc
  synthetic_scene.cc
  truth_frame.cc
  undistortion.cc
)
target_include_directories(photomodel_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(photomodel_engine photomodel_git_commit)
find_package(hwy REQUIRED)
find_package(pagmo REQUIRED)
find_package(NLopt REQUIRED)  # the local refinement's derivative-free methods; nlopt.hpp (libnlopt-cxx-dev) wraps the C API
# Bit-identical fast and reference fitness need the same float operations in the same order:
# no fused multiply-add contraction anywhere in the engine.
target_compile_options(photomodel_engine PRIVATE -ffp-contract=off)
# Highway's kernels include themselves once per SIMD target (foreach_target.h): no shared prefix,
# and each its own translation unit in unity builds (two in one unit leave the second with the
# scalar target only).
set_source_files_properties(fitness_kernel.cc continuous_fitness_kernel.cc hue_kernel.cc
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(photomodel_engine
  PUBLIC opencv_core opencv_imgproc opencv_calib3d opencv_features2d Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE hwy::hwy Pagmo::pagmo NLopt::nlopt
  PRIVATE photomodel_warnings)

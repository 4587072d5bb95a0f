# photomodel_hw: live stereo cameras (OpenCV videoio), stereo calibration and the PA10 arm.
find_package(OpenCV 4 REQUIRED COMPONENTS videoio calib3d)
add_library(photomodel_hw
  calibration/chessboard.cc
  calibration/hand_eye.cc
  calibration/hand_eye_refinement.cc
  calibration/image_list.cc
  calibration/stereo_calibration.cc
  camera/camera_settings.cc
  camera/live_frame_source.cc
  camera/single_camera.cc
  camera/stereo_capture.cc
  camera/video_source_spec.cc
  pa10/arcnet_packet.cc
  pa10/arm.cc
  pa10/simulated_arm.cc
  pa10/simulated_controller.cc
  pa10/clock.cc
  pa10/joint_trajectory.cc
  pa10/pa10_arcnet_arm.cc
  pa10/pa10_config.cc
  pa10/pa10_inverse_kinematics.cc
  pa10/pa10_kinematics.cc
  pa10/pa10_status.cc
  pa10/transport.cc
  session/capture_session.cc
  session/dataset_recorder.cc
  session/live_experiment_source.cc
  session/operator_prompt.cc
  session/session_arm.cc
)
target_link_libraries(photomodel_hw
  PUBLIC photomodel_engine photomodel_datasets opencv_videoio opencv_calib3d
  PRIVATE photomodel_warnings)

cmake_minimum_required(VERSION 3.25)
project(photomodel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHOTOMODEL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PHOTOMODEL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PHOTOMODEL_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

# Warnings on and clean, for our targets only. Every target of ours links this, so it also carries
# the precompiled headers (cmake/precompiled_headers.cmake).
add_library(photomodel_warnings INTERFACE)
target_compile_options(photomodel_warnings INTERFACE -Wall -Wextra -Wpedantic)
include(cmake/precompiled_headers.cmake)
photomodel_precompile_common_headers(photomodel_warnings)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d features2d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Where run-time data (spectra, cloth catalog, reference tables) is found: the source tree,
# so a build directory works without installing. Overridable by the PHOTOMODEL_DATA_DIR env var.
set(PHOTOMODEL_SOURCE_DATA_DIR "${CMAKE_SOURCE_DIR}")

# Version and build facts for provenance. The git commit is read at every build (the target
# below), not at configure time, so it names what was actually built.
configure_file(engine/build_info.h.in ${CMAKE_BINARY_DIR}/generated/engine/build_info.h @ONLY)
set(PHOTOMODEL_GIT_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/engine/git_commit.cc)
add_custom_target(photomodel_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${PHOTOMODEL_GIT_COMMIT_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_git_commit.cmake
  BYPRODUCTS ${PHOTOMODEL_GIT_COMMIT_SOURCE}
  COMMENT "Reading the git commit")

add_subdirectory(engine)
add_subdirectory(datasets)
add_subdirectory(hw)
add_subdirectory(reports)
add_subdirectory(labfit)
add_subdirectory(apps/photomodel)

if(PHOTOMODEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(PHOTOMODEL_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
  endif()
endif()
if(PHOTOMODEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

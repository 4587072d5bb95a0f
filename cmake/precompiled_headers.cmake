# Precompiled headers. Nearly every translation unit parses the same standard library, OpenCV core,
# Eigen and nlohmann-json headers (2-3 s each per file at -O2); parsing them once per target instead
# cuts a clean build's compile time (docs/building.md gives the measured figures). A pure build-speed
# device: every file still includes what it uses, so switching it off must keep the build working.
option(PHOTOMODEL_PRECOMPILED_HEADERS "Precompile the common third-party headers of each target" ON)

# The headers go on `target`'s interface, so each target linking it precompiles them once for itself
# (with its own flags, as a precompiled header must be).
function(photomodel_precompile_common_headers target)
  if(NOT PHOTOMODEL_PRECOMPILED_HEADERS)
    return()
  endif()
  target_precompile_headers(${target} INTERFACE
    <algorithm> <cmath> <cstdint> <filesystem> <map> <memory> <optional> <sstream> <string> <vector>
    <opencv2/core.hpp> <Eigen/Core> <nlohmann/json.hpp>)
endfunction()

# Test programs add GoogleTest's header to their own precompiled header.
function(photomodel_precompile_test_headers target)
  if(PHOTOMODEL_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE <gtest/gtest.h>)
  endif()
endfunction()

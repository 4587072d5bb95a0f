// Errors raised on bad user input (files, specs, images, calibration, command lines).
// The CLI turns an InputError into one clear message and exit code 2; anything else is a bug or a
// system failure (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace photomodel {

class InputError : public std::runtime_error {
 public:
  // `where` names the file and/or field (e.g. "rig.json: left.camera.fx"); `what` says what is wrong
  // and what was expected.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace photomodel

// Errors raised on bad user input (files, specs, images, calibration, command lines).
// The CLI turns an InputError into one clear message and exit code 2; anything else is a bug or a
// system failure (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace photomodel {

// Messages longer than this are cut (a list of every problem of a huge input once reached 10 MB);
// the cut says how much was left out.
inline constexpr size_t kMaxMessageLength = 4000;

// Defined out of line: inlined into every throw, GCC 12 warns (-Wstringop-overflow) about the
// cut on paths it cannot rule out.
std::string CappedMessage(std::string text);

class InputError : public std::runtime_error {
 public:
  // `where` names the file and/or field (e.g. "rig.json: left.camera.fx"); `what` says what is wrong
  // and what was expected.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(CappedMessage(where.empty() ? what : where + ": " + what)) {}
  explicit InputError(const std::string& what) : std::runtime_error(CappedMessage(what)) {}
};

}  // namespace photomodel

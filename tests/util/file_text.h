// A whole file as a string, for tests that check what a program wrote. Empty when the file is
// missing: the test's own expectation on the content then fails with the path in its message.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace photomodel::testing {

inline std::string ReadFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace photomodel::testing

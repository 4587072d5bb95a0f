#include "apps/photomodel/cli_errors.h"

#include <vector>

#include "engine/json_reader.h"  // NearestName

namespace photomodel::cli {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "--modle" -> "unknown option --modle (did you mean --model?)"; a stray word -> "unexpected
// argument".
std::string Unexpected(const std::string& arg, const CLI::App& command) {
  if (arg.rfind("-", 0) != 0) return "unexpected argument \"" + arg + "\"";
  const std::string name = arg.substr(0, arg.find('='));
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options())
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  std::string message = "unknown option " + name;
  if (auto near = NearestName(name, names)) message += " (did you mean " + *near + "?)";
  return message;
}

}  // namespace

std::string ParseErrorMessage(const CLI::ParseError& error, const CLI::App& command) {
  const std::string what = error.what();
  // An argument nobody took comes first: CLI11 checks required options before it complains about
  // extras, but "--modle" is the cause of "missing --model".
  const std::vector<std::string> extras = command.remaining();
  if (!extras.empty()) return Unexpected(extras.front(), command);
  if (dynamic_cast<const CLI::RequiredError*>(&error) && EndsWith(what, " is required")) {
    const std::string name = what.substr(0, what.size() - std::string(" is required").size());
    return (name.rfind("-", 0) == 0 ? "missing required option " : "missing argument ") + name;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
    // "--out: At Most 1 required but received 2"
    const size_t colon = what.find(": At Most 1 required");
    if (colon != std::string::npos) return what.substr(0, colon) + " given more than once";
  }
  return what;
}

}  // namespace photomodel::cli

#include "apps/photomodel/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel::cli {

Args::Args(std::string command, std::string summary, std::vector<OptionSpec> specs, int argc,
           char** argv, int first)
    : command_(std::move(command)), summary_(std::move(summary)), specs_(std::move(specs)) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    bool has_inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_inline_value = true;
    }
    const OptionSpec* spec = Find(name);
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& s : specs_) names.push_back(s.name);
      std::string message = "unknown option --" + name;
      if (auto near = NearestName(name, names)) message += " (did you mean --" + *near + "?)";
      throw InputError(command_, message + "; see `photomodel " + command_ + " --help`");
    }
    if (spec->value_name.empty()) {
      if (has_inline_value) throw InputError(command_, "--" + name + " takes no value");
      values_[name].push_back("true");
      continue;
    }
    if (!has_inline_value) {
      if (i + 1 >= argc) throw InputError(command_, "--" + name + " expects " + spec->value_name);
      value = argv[++i];
    }
    if (!spec->repeatable && values_.count(name))
      throw InputError(command_, "--" + name + " given more than once");
    values_[name].push_back(value);
  }
}

const OptionSpec* Args::Find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

std::string Args::HelpText() const {
  std::ostringstream out;
  out << "usage: photomodel " << command_ << " [options]\n\n" << summary_ << "\n\noptions:\n";
  for (const auto& s : specs_) {
    std::string left = "  --" + s.name + (s.value_name.empty() ? "" : " " + s.value_name);
    if (left.size() < 30) left.resize(30, ' ');
    else left += "\n" + std::string(30, ' ');
    out << left << s.help << (s.repeatable ? " (repeatable)" : "") << "\n";
  }
  out << "  --help                      show this help\n";
  return out.str();
}

bool Args::Has(const std::string& name) const { return values_.count(name) > 0; }

std::string Args::Get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    const OptionSpec* spec = Find(name);
    throw InputError(command_, "missing required option --" + name +
                                   (spec && !spec->value_name.empty() ? " " + spec->value_name : ""));
  }
  return it->second.back();
}

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  return Has(name) ? Get(name) : fallback;
}

std::vector<std::string> Args::GetAll(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::GetDouble(const std::string& name, double fallback) const {
  if (!Has(name)) return fallback;
  const std::string text = Get(name);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw InputError(command_, "--" + name + " expects a number, got \"" + text + "\"");
  return v;
}

long GetIntValue(const std::string& command, const std::string& name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno != 0)
    throw InputError(command, "--" + name + " expects an integer, got \"" + text + "\"");
  return v;
}

long Args::GetInt(const std::string& name, long fallback) const {
  return Has(name) ? GetIntValue(command_, name, Get(name)) : fallback;
}

}  // namespace photomodel::cli

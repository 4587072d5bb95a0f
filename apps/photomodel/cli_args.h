// A small declarative command-line parser: each command declares its options once, and gets
// parsing, validation ("--sampling-step expects an integer") and --help text from that.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace photomodel::cli {

struct OptionSpec {
  std::string name;         // without dashes: "model"
  std::string value_name;   // "FILE"; empty for a flag
  std::string help;
  bool repeatable = false;
};

class Args {
 public:
  // Parses argv[first..argc); throws InputError on unknown options or missing values.
  Args(std::string command, std::string summary, std::vector<OptionSpec> specs, int argc,
       char** argv, int first);

  bool HelpRequested() const { return help_; }
  std::string HelpText() const;

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name) const;  // required
  std::string Get(const std::string& name, const std::string& fallback) const;
  std::vector<std::string> GetAll(const std::string& name) const;
  double GetDouble(const std::string& name, double fallback) const;
  long GetInt(const std::string& name, long fallback) const;
  const std::vector<std::string>& Positional() const { return positional_; }

 private:
  const OptionSpec* Find(const std::string& name) const;
  std::string command_, summary_;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace photomodel::cli

#include "apps/photomodel/cli_app.h"

#include <opencv2/core/utils/logger.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/photomodel/cli_errors.h"
#include "apps/photomodel/commands.h"
#include "engine/build_info.h"
#include "engine/error.h"

namespace photomodel::cli {
namespace {

constexpr size_t kHelpWidth = 100;  // columns of --help text
constexpr size_t kNameColumn = 34;  // where option descriptions start

// `text` broken at spaces into lines of at most `width` columns; its own line breaks are kept.
std::string Wrapped(const std::string& text, size_t width) {
  std::string out, line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n') {
      flush_word();
      if (c == '\n') {
        out += line + "\n";
        line.clear();
      }
    } else {
      word.push_back(c);
    }
  }
  flush_word();
  return out + line;
}

// CLI11's help, with long option descriptions and footers wrapped (CLI11 2.1 does not wrap).
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_desc(const CLI::Option* opt) const override {
    return Wrapped(opt->get_description(), kHelpWidth - kNameColumn);
  }
  std::string make_footer(const CLI::App* app) const override {
    return app->get_footer().empty() ? std::string() : Wrapped(app->get_footer(), kHelpWidth) + "\n";
  }
};

std::string VersionText() {
  return std::string("photomodel ") + build_info::kVersion + " (" + build_info::GitCommit() + ", " +
         build_info::kBuildType + ", " + build_info::kCompiler + ")";
}

// In `photomodel --help` order.
std::vector<Command> AddCommands(CLI::App& app) {
  return {AddModelCommand(app),     AddFitnessCommand(app),     AddEstimateCommand(app),
          AddTrackCommand(app),     AddScanCommand(app),        AddRenderCommand(app),
          AddRigImportCommand(app), AddSimulateCommand(app),    AddFitLabCommand(app),
          AddDatasetCommand(app),   AddReportCommand(app),      AddExportBopCommand(app),
          AddCalibrateCommand(app), AddCaptureTestCommand(app), AddArmCommand(app),
          AddCaptureCommand(app),   AddRunCommand(app),         AddMergeCommand(app),
          AddSlurmCommand(app)};
}

std::string& CommandLineStore() {
  static std::string text;
  return text;
}

const Command* Find(const std::vector<Command>& commands, const char* name) {
  for (const Command& c : commands)
    if (c.app->get_name() == name) return &c;
  return nullptr;
}

}  // namespace

const std::string& CommandLineText() { return CommandLineStore(); }

int RunCli(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) CommandLineStore().append(i ? " " : "").append(argv[i]);
  // Errors are the project's own messages (issue 14): OpenCV's warnings ("[ WARN:...] imread_:
  // can't open/read file" at an image sequence's end) only when OPENCV_LOG_LEVEL asks for them.
  if (std::getenv("OPENCV_LOG_LEVEL") == nullptr)
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  CLI::App app(std::string("photomodel ") + build_info::kVersion +
                   ": photo-model-based 3D pose recognition of cloths (GA, stereo)",
               "photomodel");
  auto formatter = std::make_shared<HelpFormatter>();
  formatter->label("Usage", "usage");
  formatter->label("SUBCOMMAND", "COMMAND");
  formatter->column_width(kNameColumn);
  app.formatter(formatter);
  app.set_version_flag("--version", VersionText(), "print the version and build and exit");
  app.require_subcommand(1);
  app.footer(
      "photomodel COMMAND --help for a command's arguments and options.\n"
      "Exit codes: 0 success, 1 failure, 2 bad input or usage, 3 a regression found by "
      "report --compare --fail-on-regression.");
  const std::vector<Command> commands = AddCommands(app);
  for (const Command& c : commands) c.app->group("commands");

  if (argc < 2) {
    std::cout << app.help();
    return kExitBadInput;
  }
  if (!std::strcmp(argv[1], "help")) {
    std::cout << app.help();
    return kExitOk;
  }
  const Command* chosen = Find(commands, argv[1]);
  if (!chosen && argv[1][0] != '-') {
    std::fprintf(stderr, "photomodel: unknown command \"%s\"\n\n", argv[1]);
    std::cout << app.help();
    return kExitBadInput;
  }
  const std::string name = chosen ? chosen->app->get_name() : std::string();
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::ParseError& e) {
    const std::string message = CappedMessage(ParseErrorMessage(e, chosen ? *chosen->app : app));
    if (chosen)
      std::fprintf(stderr, "photomodel %s: error: %s; see `photomodel %s --help`\n", name.c_str(),
                   message.c_str(), name.c_str());
    else
      std::fprintf(stderr, "photomodel: error: %s; see `photomodel --help`\n", message.c_str());
    return kExitBadInput;
  }
  if (!chosen) return kExitBadInput;  // CLI11 requires a command; only --help/--version end early
  try {
    return chosen->run();
  } catch (const InputError& e) {
    std::fprintf(stderr, "photomodel %s: error: %s\n", name.c_str(), e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "photomodel %s: failure: %s\n", name.c_str(), CappedMessage(e.what()).c_str());
    return kExitFailure;
  }
}

}  // namespace photomodel::cli

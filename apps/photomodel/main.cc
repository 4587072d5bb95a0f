// photomodel: one CLI, subcommands (apps/photomodel/commands.h). Exit codes: 0 success, 1
// failure, 2 bad input or usage, 3 a regression found by `report --compare --fail-on-regression`.
#include "apps/photomodel/cli_app.h"

int main(int argc, char** argv) { return photomodel::cli::RunCli(argc, argv); }

// The photomodel command line: every subcommand (commands.h) under one CLI11 app, the parse, and
// the mapping of what went wrong to an exit code and one message on stderr.
#pragma once

namespace photomodel::cli {

// Parses argv and runs the chosen command; returns the process exit code (commands.h).
int RunCli(int argc, char** argv);

}  // namespace photomodel::cli

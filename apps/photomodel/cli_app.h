// The photomodel command line: every subcommand (commands.h) under one CLI11 app, the parse, and
// the mapping of what went wrong to an exit code and one message on stderr.
#pragma once

#include <string>

namespace photomodel::cli {

// Parses argv and runs the chosen command; returns the process exit code (commands.h).
int RunCli(int argc, char** argv);

// The command line RunCli was given, its words joined by spaces (for provenance records).
const std::string& CommandLineText();

}  // namespace photomodel::cli

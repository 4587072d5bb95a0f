// photomodel merge: shard run directories (photomodel run --shard K/N) -> one run directory.
#include <cstdio>
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/batch/run_merge.h"
#include "engine/error.h"

namespace photomodel::cli {

int RunMerge(int argc, char** argv) {
  Args args(
      "merge",
      "Merge the run directories of every shard of one run into OUT, ordered as an unsharded run. "
      "Usage: photomodel merge OUT SHARD_DIR...",
      {}, argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const auto& p = args.Positional();
  if (p.size() < 2) throw InputError("merge", "expected OUT and at least one SHARD_DIR");
  const std::vector<std::string> shards(p.begin() + 1, p.end());
  const MergeSummary s = MergeRuns(p[0], shards);
  std::printf("%s: merged %zu shards, %zu trials, %zu distribution files\n", p[0].c_str(), s.shards,
              s.trials, s.distributions);
  return 0;
}

}  // namespace photomodel::cli

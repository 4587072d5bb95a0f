// photomodel merge: shard run directories (photomodel run --shard K/N) -> one run directory.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/photomodel/commands.h"
#include "engine/batch/run_merge.h"

namespace photomodel::cli {
namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> shards;
};

int Merge(const MergeArgs& a) {
  const MergeSummary s = MergeRuns(a.out, a.shards);
  std::printf("%s: merged %zu shards, %zu trials, %zu distribution files\n", a.out.c_str(),
              s.shards, s.trials, s.distributions);
  return kExitOk;
}

}  // namespace

Command AddMergeCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("merge", "merge shard run directories into one run");
  cmd->footer(
      "Merges the run directories of every shard of one run (photomodel run --shard K/N) into "
      "OUT, ordered as an unsharded run (docs/run_directory.md).");
  auto a = std::make_shared<MergeArgs>();
  cmd->add_option("OUT", a->out, "merged run directory (absent or empty)")->required()->type_name("DIR");
  cmd->add_option("SHARD_DIR", a->shards, "the shards' run directories")->required()->type_name("DIR");
  return {cmd, [a] { return Merge(*a); }};
}

}  // namespace photomodel::cli

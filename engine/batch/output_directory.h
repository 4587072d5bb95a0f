// What each writer may write into (docs/run_directory.md, "Who writes where"): an output directory
// must be absent, empty, or already of the writer's own kind; anything else needs --overwrite,
// and a run directory is never written by anyone but the run (and merge) that created it.
#pragma once

#include <string>

namespace photomodel {

enum class OutputKind {
  kDataset,  // simulate, capture: manifest.json with "frames"
  kScene,    // render: rig.json, truth.json, left.png, ...
  kReport,   // report: index.html, report.md
};

// A directory `run` or `merge` made: spec.resolved.json or run.lock, or a manifest.json with a
// "spec_hash".
bool IsRunDirectory(const std::string& dir);

// Throws InputError naming `dir` and `option` (e.g. "--out") unless `dir` is absent, empty, of
// `kind` (when `same_kind_ok`), or `overwrite` is set; a run directory is refused even then.
void RequireOwnOutput(const std::string& dir, OutputKind kind, bool same_kind_ok, bool overwrite,
                      const std::string& command);

}  // namespace photomodel

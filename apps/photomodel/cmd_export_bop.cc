// photomodel export-bop: a run directory -> a BOP dataset with results files, for the BOP
// toolkit's pose evaluation (reports/bop_export.h, reports/README.md "BOP export").
#include <cstdio>
#include <memory>

#include "apps/photomodel/commands.h"
#include "reports/bop_export.h"

namespace photomodel::cli {
namespace {

struct ExportBopArgs {
  std::string run_dir;
  std::optional<std::string> out, dataset;
};

int ExportBopCommand(const ExportBopArgs& a) {
  const RunData run = ReadRun(a.run_dir);
  const std::string out = a.out.value_or(a.run_dir + "/bop");
  const std::string dataset = a.dataset ? *a.dataset : BopDatasetNameOf(run);
  const BopExportSummary s = ExportBop(run, out, dataset);
  std::printf("BOP dataset %s: %d images (%d with a ground truth)\n", s.dataset_dir.c_str(),
              s.images, s.images_with_truth);
  std::printf("results in %s: %zu files\n", s.results_dir.c_str(), s.result_files.size());
  for (const auto& f : s.result_files) std::printf("  %s\n", f.c_str());
  for (const auto& f : s.empty_files) std::printf("  (not written, no estimate: %s)\n", f.c_str());
  return kExitOk;
}

}  // namespace

Command AddExportBopCommand(CLI::App& parent) {
  CLI::App* cmd =
      parent.add_subcommand("export-bop", "run directory -> BOP dataset + results files");
  cmd->footer(
      "Writes the run directory (docs/run_directory.md; it needs rig.json and models/) as a BOP "
      "dataset: DIR/NAME/ (camera.json, test_targets_bop19.json, models/ and models_eval/ with "
      "obj_XXXXXX.ply and models_info.json, test/<scene>/scene_camera.json, scene_gt.json, "
      "scene_gt_info.json, frames.csv mapping the ids) and DIR/results/ with one "
      "photomodel-<setting>_NAME-test.csv per setting (the best trial of each frame) and one "
      "photomodel-<setting>-trial<k>_NAME-test.csv per trial index.");
  auto a = std::make_shared<ExportBopArgs>();
  cmd->add_option("RUN_DIR", a->run_dir, "the run directory")->required()->type_name("DIR");
  cmd->add_option("--out", a->out, "export directory (default RUN_DIR/bop)")->type_name("DIR");
  cmd->add_option("--dataset", a->dataset,
                  "BOP dataset name, letters and digits (default: the experiment's name)")
      ->type_name("NAME");
  return {cmd, [a] { return ExportBopCommand(*a); }};
}

}  // namespace photomodel::cli

// photomodel export-bop: a run directory -> a BOP dataset with results files, for the BOP
// toolkit's pose evaluation (reports/bop_export.h, reports/README.md "BOP export").
#include <cstdio>
#include <iostream>

#include "apps/photomodel/cli_args.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "reports/bop_export.h"

namespace photomodel::cli {

int RunExportBop(int argc, char** argv) {
  Args args("export-bop",
            "photomodel export-bop RUN_DIR [--out DIR] [--dataset NAME]: the run directory "
            "(docs/run_directory.md; it needs rig.json and models/) as a BOP dataset: "
            "DIR/NAME/ (camera.json, test_targets_bop19.json, models/ and models_eval/ with "
            "obj_XXXXXX.ply and models_info.json, test/<scene>/scene_camera.json, scene_gt.json, "
            "scene_gt_info.json, frames.csv mapping the ids) and DIR/results/ with one "
            "photomodel-<setting>_NAME-test.csv per setting (the best trial of each frame) and "
            "one photomodel-<setting>-trial<k>_NAME-test.csv per trial index. DIR defaults to "
            "RUN_DIR/bop; NAME (letters and digits) to the experiment's name.",
            {{"out", "DIR", "export directory (default RUN_DIR/bop)"},
             {"dataset", "NAME", "BOP dataset name, letters and digits (default: from the spec)"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  if (args.Positional().size() != 1)
    throw InputError("export-bop",
                     "expected one run directory: photomodel export-bop RUN_DIR [--out DIR]");
  const std::string run_dir = args.Positional()[0];
  const RunData run = ReadRun(run_dir);
  const std::string out = args.Get("out", run_dir + "/bop");
  const std::string dataset = args.Has("dataset") ? args.Get("dataset") : BopDatasetNameOf(run);
  const BopExportSummary s = ExportBop(run, out, dataset);
  std::printf("BOP dataset %s: %d images (%d with a ground truth)\n", s.dataset_dir.c_str(),
              s.images, s.images_with_truth);
  std::printf("results in %s: %zu files\n", s.results_dir.c_str(), s.result_files.size());
  for (const auto& f : s.result_files) std::printf("  %s\n", f.c_str());
  for (const auto& f : s.empty_files)
    std::printf("  (not written, no estimate: %s)\n", f.c_str());
  return 0;
}

}  // namespace photomodel::cli

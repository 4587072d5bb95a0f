// photomodel: one CLI, subcommands. Exit codes: 0 success, 1 failure, 2 bad input.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "apps/photomodel/commands.h"
#include "engine/build_info.h"
#include "engine/error.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"model", photomodel::cli::RunModel, "make a photo-model from model-camera images"},
    {"fitness", photomodel::cli::RunFitness, "fitness F, F_L, F_R at given poses"},
    {"estimate", photomodel::cli::RunEstimate, "recognise the pose in a stereo pair (GA)"},
    {"scan", photomodel::cli::RunScan, "fitness distribution over x-y or an angle"},
    {"render", photomodel::cli::RunRender, "render an ideal synthetic stereo pair"},
    {"rig-import", photomodel::cli::RunRigImport, "OpenCV stereo calibration -> rig JSON"},
    {"simulate", photomodel::cli::RunSimulate, "render a dataset with the spectral stereo simulator"},
    {"fit-lab", photomodel::cli::RunFitLab, "fit the simulated lab to a measured fitness table -> preset"},
    {"dataset", photomodel::cli::RunDataset, "check or summarise a dataset directory"},
    {"report", photomodel::cli::RunReport, "run directory -> tables, figures, report; --compare"},
    {"export-bop", photomodel::cli::RunExportBop, "run directory -> BOP dataset + results files"},
    {"calibrate", photomodel::cli::RunCalibrate, "chessboard stereo pairs -> rig JSON"},
    {"capture-test", photomodel::cli::RunCaptureTest, "grab paired frames from live sources"},
    {"arm", photomodel::cli::RunArm, "PA10 kinematics and simulated/ARCNET arm moves"},
    {"capture", photomodel::cli::RunCapture, "capture session -> dataset (model images, stereo pairs)"},
    {"run", photomodel::cli::RunRun, "run an experiment spec -> run directory (resumable, --shard)"},
    {"merge", photomodel::cli::RunMerge, "merge shard run directories into one run"},
    {"slurm", photomodel::cli::RunSlurm, "write Slurm array + merge job scripts for a spec"},
};

void PrintUsage() {
  std::printf("photomodel %s: photo-model-based 3D pose recognition of cloths (GA, stereo)\n\n",
              photomodel::build_info::kVersion);
  std::printf("usage: photomodel COMMAND [options]   (photomodel COMMAND --help for details)\n\n");
  std::printf("commands:\n");
  for (const auto& c : kCommands) std::printf("  %-12s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    PrintUsage();
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("photomodel %s (%s, %s, %s)\n", photomodel::build_info::kVersion,
                photomodel::build_info::GitCommit(), photomodel::build_info::kBuildType,
                photomodel::build_info::kCompiler);
    return 0;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc, argv);
    } catch (const photomodel::InputError& e) {
      std::fprintf(stderr, "photomodel %s: error: %s\n", c.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "photomodel %s: failure: %s\n", c.name,
                   photomodel::CappedMessage(e.what()).c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "photomodel: unknown command \"%s\"\n\n", argv[1]);
  PrintUsage();
  return 2;
}

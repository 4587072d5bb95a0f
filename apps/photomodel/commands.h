// The subcommands of `photomodel`. Each returns the process exit code: 0 success, 2 bad input
// (InputError, reported by main), 1 failure.
#pragma once

namespace photomodel::cli {

int RunModel(int argc, char** argv);
int RunFitness(int argc, char** argv);
int RunEstimate(int argc, char** argv);
int RunScan(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunRigImport(int argc, char** argv);
int RunSimulate(int argc, char** argv);
int RunDataset(int argc, char** argv);
int RunReport(int argc, char** argv);
int RunExportBop(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunCaptureTest(int argc, char** argv);
int RunArm(int argc, char** argv);
int RunCapture(int argc, char** argv);
int RunRun(int argc, char** argv);
int RunMerge(int argc, char** argv);
int RunSlurm(int argc, char** argv);
int RunFitLab(int argc, char** argv);

}  // namespace photomodel::cli

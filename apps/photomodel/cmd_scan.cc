// photomodel scan: fitness distributions (full search over a slice), as in Figs. 12-23.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "apps/photomodel/cli_common.h"
#include "engine/error.h"
#include "apps/photomodel/commands.h"
#include "engine/fitness.h"
#include "engine/scan.h"

namespace photomodel::cli {
namespace {

Axis ParseAxis(const std::string& text, const std::string& where) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ':')) {
    char* end = nullptr;
    v.push_back(std::strtod(item.c_str(), &end));
    if (end == item.c_str() || *end != '\0')
      throw InputError(where, "\"" + text + "\": expected START:STOP:STEP");
  }
  if (v.size() != 3) throw InputError(where, "\"" + text + "\": expected START:STOP:STEP");
  Axis a{v[0], v[1], v[2]};
  a.Validate(where);
  return a;
}

}  // namespace

int RunScan(int argc, char** argv) {
  auto specs = StereoInputSpecs();
  specs.push_back(FitnessOptionsSpec());
  specs.push_back({"base", "X,Y,Z,E1,E2,E3", "pose the slice goes through (e.g. the true or best pose)"});
  specs.push_back({"x", "START:STOP:STEP", "x axis in mm (x-y scan)"});
  specs.push_back({"y", "START:STOP:STEP", "y axis in mm (x-y scan)"});
  specs.push_back({"angle", "START:STOP:STEP", "rotation angles in degrees (angle scan)"});
  specs.push_back({"axis", "z|x|y", "rotation axis of the angle scan (default z, the optical axis)"});
  specs.push_back({"out", "FILE", "output .csv or .json (default: CSV to stdout)"});
  Args args("scan",
            "Full search of the fitness over an x-y grid (--x, --y) or over a rotation angle "
            "(--angle), through --base.",
            specs, argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const Pose base = ParsePose(args.Get("base"), "--base");
  const bool xy = args.Has("x") || args.Has("y");
  if (xy == args.Has("angle"))
    throw InputError("scan", "give either --x and --y (x-y scan) or --angle (angle scan)");
  const FitnessOptions options = LoadFitnessOptions(args);
  const StereoInputs in = LoadStereoInputs(args);
  const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, options.hue);
  const FitnessEvaluator fitness(in.model, frame, options);
  const Objective objective = [&](const Pose& p) { return fitness.F(p); };
  const std::string out = args.Get("out", "-");
  const bool json = out.size() > 5 && out.substr(out.size() - 5) == ".json";
  std::string text;
  if (xy) {
    const XyScan scan = ScanXy(objective, base, ParseAxis(args.Get("x"), "--x"), ParseAxis(args.Get("y"), "--y"));
    text = json ? XyScanToJson(scan).dump(1) + "\n" : XyScanToCsv(scan);
  } else {
    const RotationAxis axis = RotationAxisFromString(args.Get("axis", "z"), "--axis");
    const AngleScan scan = ScanAngle(objective, base, axis, ParseAxis(args.Get("angle"), "--angle"));
    text = json ? AngleScanToJson(scan).dump(1) + "\n" : AngleScanToCsv(scan);
  }
  WriteText(out, text);
  if (out != "-") std::fprintf(stderr, "wrote %s\n", out.c_str());
  return 0;
}

}  // namespace photomodel::cli

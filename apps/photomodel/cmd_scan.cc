// photomodel scan: fitness distributions (full search over a slice), as in Figs. 12-23.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/cli_numbers.h"
#include "apps/photomodel/commands.h"
#include "engine/error.h"
#include "engine/fitness.h"
#include "engine/scan.h"

namespace photomodel::cli {
namespace {

struct ScanArgs {
  StereoPaths inputs;
  std::optional<std::string> fitness_options, x, y, angle;
  std::string base, axis = "z", out = "-";
};

Axis ParseAxis(const std::string& text, const std::string& where) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ':')) {
    const std::optional<double> value = ParseDecimalNumber(item);
    if (!value) throw InputError(where, "\"" + text + "\": expected START:STOP:STEP (decimal numbers)");
    v.push_back(*value);
  }
  if (v.size() != 3) throw InputError(where, "\"" + text + "\": expected START:STOP:STEP");
  Axis a{v[0], v[1], v[2]};
  a.Validate(where);
  return a;
}

int Scan(const ScanArgs& a) {
  const Pose base = ParsePose(a.base, "--base");
  const bool xy = a.x.has_value();
  if (!xy && !a.angle) throw InputError("give either --x and --y (x-y scan) or --angle (angle scan)");
  const FitnessOptions options = LoadFitnessOptions(a.fitness_options);
  const StereoInputs in = LoadStereoInputs(a.inputs);
  const PreparedFrame frame = PrepareFrame(in.rig, in.left_rgb, in.right_rgb, options.hue);
  const FitnessEvaluator fitness(in.model, frame, options);
  const Objective objective = [&](const Pose& p) { return fitness.F(p); };
  const bool json = a.out.size() > 5 && a.out.substr(a.out.size() - 5) == ".json";
  std::string text;
  if (xy) {
    const XyScan scan = ScanXy(objective, base, ParseAxis(*a.x, "--x"), ParseAxis(*a.y, "--y"));
    text = json ? XyScanToJson(scan).dump(1) + "\n" : XyScanToCsv(scan);
  } else {
    const RotationAxis axis = RotationAxisFromString(a.axis, "--axis");
    const AngleScan scan = ScanAngle(objective, base, axis, ParseAxis(*a.angle, "--angle"));
    text = json ? AngleScanToJson(scan).dump(1) + "\n" : AngleScanToCsv(scan);
  }
  WriteText(a.out, text);
  if (a.out != "-") std::fprintf(stderr, "wrote %s\n", a.out.c_str());
  return kExitOk;
}

}  // namespace

Command AddScanCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("scan", "fitness distribution over x-y or an angle");
  cmd->footer(
      "Full search of the fitness over an x-y grid (--x and --y) or over a rotation angle "
      "(--angle), through --base (as in the paper's Figs. 12-23).");
  auto a = std::make_shared<ScanArgs>();
  AddStereoInputs(*cmd, a->inputs, true);
  AddFitnessOptionsFile(*cmd, a->fitness_options);
  AddPose(*cmd, "--base", a->base, "pose the slice goes through (e.g. the true or best pose)")
      ->required();
  CLI::Option* x = cmd->add_option("--x", a->x, "x axis in mm (x-y scan)")->type_name("START:STOP:STEP");
  CLI::Option* y = cmd->add_option("--y", a->y, "y axis in mm (x-y scan)")->type_name("START:STOP:STEP");
  CLI::Option* angle = cmd->add_option("--angle", a->angle, "rotation angles in degrees (angle scan)")
                           ->type_name("START:STOP:STEP");
  x->needs(y);
  y->needs(x);
  angle->excludes(x)->excludes(y);
  cmd->add_option("--axis", a->axis, "rotation axis of the angle scan (default z, the optical axis)")
      ->type_name("z|x|y")
      ->check(CLI::IsMember({"z", "x", "y"}))
      ->needs(angle);
  cmd->add_option("--out", a->out, "output .csv or .json (default: CSV to stdout)")->type_name("FILE");
  return {cmd, [a] { return Scan(*a); }};
}

}  // namespace photomodel::cli

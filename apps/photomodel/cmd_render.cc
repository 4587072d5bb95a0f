// photomodel render: an ideal synthetic stereo pair (and model images) at a given pose.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/photomodel/cli_common.h"
#include "apps/photomodel/commands.h"
#include "datasets/image_io.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"
#include "engine/pose_json.h"
#include "engine/synthetic_scene.h"

namespace photomodel::cli {
namespace {

struct RenderArgs {
  std::optional<std::string> pose, texture, rig;
  std::optional<double> mm_per_texel;
  std::string out_dir;
  bool overwrite = false;
};

int Render(const RenderArgs& a) {
  const Pose pose = a.pose ? ParsePose(*a.pose, "--pose") : ObservationPose();
  PlanarCloth cloth = DemoShirt();
  if (a.texture) {
    cloth.texture_rgba = ReadImageRaw(*a.texture);
    if (cloth.texture_rgba.depth() != CV_8U || cloth.texture_rgba.channels() != 4)
      throw InputError(*a.texture, "expected an 8-bit RGBA texture (alpha marks the cloth)");
  }
  cloth.mm_per_texel = a.mm_per_texel.value_or(1.0);
  const StereoRig rig = a.rig ? LoadRig(*a.rig) : DefaultRig();
  const std::filesystem::path dir = a.out_dir;
  RequireOwnOutput(dir.string(), OutputKind::kScene, true, a.overwrite, "render");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create directory: " + ec.message());
  const StereoFrame frame = RenderIdealStereoFrame(rig, cloth, pose, DefaultBackgroundRgb());
  const ModelImagePair model_images = RenderIdealModelImages(DefaultModelCamera(), cloth, DefaultBackgroundRgb());
  WriteImage((dir / "left.png").string(), frame.left_rgb);
  WriteImage((dir / "right.png").string(), frame.right_rgb);
  WriteImage((dir / "model_background.png").string(), model_images.background_rgb);
  WriteImage((dir / "model_cloth.png").string(), model_images.cloth_rgb);
  SaveRig(rig, (dir / "rig.json").string());
  SaveModelCamera(DefaultModelCamera(), (dir / "model_camera.json").string());
  WriteJsonFile((dir / "truth.json").string(), PoseToJson(pose));
  std::cout << "wrote " << dir.string() << "/{left,right,model_background,model_cloth}.png, rig.json, "
            << "model_camera.json, truth.json\n";
  return kExitOk;
}

}  // namespace

Command AddRenderCommand(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("render", "render an ideal synthetic stereo pair");
  cmd->footer(
      "Renders an ideal synthetic example (planar textured cloth on a uniform sheet, no noise) for "
      "tests and demos. Writes left.png, right.png, model_background.png, model_cloth.png, "
      "rig.json, model_camera.json and truth.json into --out-dir.");
  auto a = std::make_shared<RenderArgs>();
  AddPose(*cmd, "--pose", a->pose, "hand_from_cloth, default 0,0,685,0,0,0");
  AddImageFile(*cmd, "--texture", a->texture,
               "RGBA cloth texture (alpha marks the cloth); default: the demo shirt");
  AddNumber(*cmd, "--mm-per-texel", a->mm_per_texel, 0, 1e6, true, "texture scale (default 1)");
  AddInputFile(*cmd, "--rig", a->rig, InputKind::kRig,
               "stereo rig JSON (default: the built-in FCB-IX11A-like rig)");
  cmd->add_option("--out-dir", a->out_dir, "output directory (created)")->required()->type_name("DIR");
  AddOverwrite(*cmd, a->overwrite,
               "write into a non-empty --out-dir that is not a rendered scene (never a run "
               "directory)");
  return {cmd, [a] { return Render(*a); }};
}

}  // namespace photomodel::cli

// photomodel render: an ideal synthetic stereo pair (and model images) at a given pose.
#include <filesystem>
#include <iostream>

#include "apps/photomodel/cli_common.h"
#include "engine/batch/output_directory.h"
#include "engine/error.h"
#include "apps/photomodel/commands.h"
#include "datasets/image_io.h"
#include "engine/pose_json.h"
#include "engine/synthetic_scene.h"

namespace photomodel::cli {

int RunRender(int argc, char** argv) {
  Args args("render",
            "Render an ideal synthetic example (planar textured cloth on a uniform sheet, no noise) "
            "for tests and demos.\nWrites left.png, right.png, model_background.png, "
            "model_cloth.png, rig.json, model_camera.json and truth.json into --out-dir.",
            {{"pose", "X,Y,Z,E1,E2,E3", "hand_from_cloth (default 0,0,685,0,0,0)"},
             {"texture", "IMAGE", "RGBA cloth texture (alpha marks the cloth); default: the demo shirt"},
             {"mm-per-texel", "MM", "texture scale (default 1)"},
             {"rig", "FILE", "stereo rig JSON (default: the built-in FCB-IX11A-like rig)"},
             {"out-dir", "DIR", "output directory (created)"},
             {"overwrite", "", "write into a non-empty --out-dir that is not a rendered scene "
                               "(never a run directory)"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const Pose pose = args.Has("pose") ? ParsePose(args.Get("pose"), "--pose") : ObservationPose();
  PlanarCloth cloth = DemoShirt();
  if (args.Has("texture")) {
    cloth.texture_rgba = ReadImageRaw(args.Get("texture"));
    if (cloth.texture_rgba.depth() != CV_8U || cloth.texture_rgba.channels() != 4)
      throw InputError(args.Get("texture"), "expected an 8-bit RGBA texture (alpha marks the cloth)");
  }
  cloth.mm_per_texel = args.GetDouble("mm-per-texel", 1.0);
  if (!(cloth.mm_per_texel > 0)) throw InputError("--mm-per-texel", "expected a positive scale");
  const StereoRig rig = args.Has("rig") ? LoadRig(args.Get("rig")) : DefaultRig();
  const std::filesystem::path dir = args.Get("out-dir");
  RequireOwnOutput(dir.string(), OutputKind::kScene, true, args.Has("overwrite"), "render");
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
  return 0;
}

}  // namespace photomodel::cli

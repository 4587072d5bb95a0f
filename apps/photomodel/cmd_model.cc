// photomodel model: background + cloth image + model camera -> photo-model JSON.
#include <iostream>

#include "apps/photomodel/cli_common.h"
#include "engine/error.h"
#include "apps/photomodel/commands.h"
#include "datasets/image_io.h"
#include "engine/photo_model.h"

namespace photomodel::cli {

int RunModel(int argc, char** argv) {
  Args args("model",
            "Make a photo-model (paper Sect. 3.2) from the model camera's background image and cloth "
            "image.\nS_in: pixels whose hue differs from the background's mean hue; S_out: a band "
            "around S_in.",
            {{"background", "IMAGE", "model camera image of the empty table"},
             {"cloth", "IMAGE", "model camera image with the cloth on the table"},
             {"model-camera", "FILE", "model camera JSON (camera + distance_to_table_mm)"},
             {"options", "FILE", "model options JSON (docs/formats.md); default documented there"},
             {"sampling-step", "PX", "grid step of model points in pixels (overrides --options)"},
             {"out", "FILE", "where to write the model JSON"},
             {"overlay", "IMAGE", "also write the cloth image with the model points drawn"}},
            argc, argv, 2);
  if (args.HelpRequested()) {
    std::cout << args.HelpText();
    return 0;
  }
  const std::string out_path = args.Get("out");
  ModelOptions options;
  if (args.Has("options")) {
    const Json json = ReadJsonFile(args.Get("options"), InputKind::kSpec);
    options = ModelOptionsFromJson(JsonReader(json, args.Get("options")));
  }
  options.sampling_step_px = static_cast<int>(args.GetInt("sampling-step", options.sampling_step_px));
  const ModelCamera model_camera = LoadModelCamera(args.Get("model-camera"));
  const cv::Mat background = ReadImageRgb8(args.Get("background"));
  const cv::Mat cloth = ReadImageRgb8(args.Get("cloth"));
  ModelImages images;
  PhotoModel model;
  try {
    model = BuildPhotoModel(background, cloth, model_camera, options, &images);
  } catch (const InputError& e) {  // name the files: the engine only sees the images
    throw InputError("--background " + args.Get("background") + " --cloth " + args.Get("cloth"), e.what());
  }
  SaveModel(model, out_path);
  if (args.Has("overlay"))
    WriteImage(args.Get("overlay"), DrawModelOverlay(cloth, model, model_camera, images));
  std::cout << "wrote " << out_path << ": " << model.inner_count() << " S_in points, "
            << model.outer_count() << " S_out points, background hue " << model.background_hue_deg
            << " deg, " << model.mm_per_px << " mm/px\n";
  return 0;
}

}  // namespace photomodel::cli

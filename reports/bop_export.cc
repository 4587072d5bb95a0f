#include "reports/bop_export.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/error.h"
#include "reports/bop_layout.h"
#include "reports/bop_models.h"
#include "reports/bop_names.h"
#include "reports/bop_results.h"
#include "reports/model_pose_errors.h"
#include "reports/table.h"

namespace photomodel {
namespace fs = std::filesystem;
namespace {

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw InputError(path.string(), "cannot write file (directory missing or read-only)");
}

void MakeDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir.string(), "cannot create the directory: " + ec.message());
}

// JSON laid out as the BOP datasets' files are: one line per top-level entry (per image, object or
// target), keys in insertion order (ids ascending).
void WriteJson(const fs::path& path, const OrderedJson& json) {
  std::string text;
  if (json.is_object() && !json.empty()) {
    for (const auto& [key, value] : json.items())
      text += (text.empty() ? "{\n  " : ",\n  ") + OrderedJson(key).dump() + ": " + value.dump();
    text += "\n}\n";
  } else if (json.is_array() && !json.empty()) {
    for (const auto& value : json) text += (text.empty() ? "[\n  " : ",\n  ") + value.dump();
    text += "\n]\n";
  } else {
    text = json.dump() + "\n";
  }
  WriteFile(path, text);
}

std::vector<double> RowMajor(const Eigen::Matrix3d& m) {
  std::vector<double> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.push_back(m(i, j));
  return v;
}

std::vector<double> Vector(const Eigen::Vector3d& t) { return {t.x(), t.y(), t.z()}; }

// The fraction of the model points that project (pinhole K, in front of the camera) into the
// image at the true pose: the frame shows one cloth and nothing occludes it, so this is the
// visible fraction up to the image border.
double VisibleFraction(const ObjectModel& object, const RigidTransform& camera_from_model,
                       const PinholeCamera& camera) {
  int inside = 0;
  for (const auto& x : object.points_in_model) {
    Eigen::Vector2d px;
    if (camera.ProjectPinhole(camera_from_model * x, &px) && px.x() >= 0 && px.y() >= 0 &&
        px.x() < camera.width && px.y() < camera.height)
      ++inside;
  }
  return static_cast<double>(inside) / static_cast<double>(object.points_in_model.size());
}

void RemoveStaleResults(const fs::path& results_dir) {
  std::error_code ec;
  std::vector<fs::path> stale;  // collected first: no removal while the directory is iterated
  for (const auto& entry : fs::directory_iterator(results_dir, ec))
    if (entry.is_regular_file() && entry.path().filename().string().rfind("photomodel", 0) == 0 &&
        entry.path().extension() == ".csv")
      stale.push_back(entry.path());
  for (const auto& path : stale)
    if (!fs::remove(path, ec) && ec)
      throw InputError(path.string(), "cannot remove the results file of an earlier export: " +
                                          ec.message());
}

}  // namespace

std::string BopDatasetNameOf(const RunData& run) {
  const bool named = run.spec.is_object() && run.spec.contains("name") && run.spec["name"].is_string();
  return DefaultBopDatasetName(named ? run.spec["name"].get<std::string>() : "");
}

BopExportSummary ExportBop(const RunData& run, const std::string& out_dir,
                           const std::string& dataset) {
  ValidateBopDatasetName(dataset, "--dataset");
  if (!run.rig)
    throw InputError(run.dir + "/rig.json",
                     "missing: the BOP export needs the rig for the camera matrix and the "
                     "hand-to-camera transform");
  if (run.trials.empty())
    throw InputError(run.dir + "/trials.jsonl", "no trial records: nothing to export");
  const BopLayout layout = MakeBopLayout(run.trials);
  std::vector<ObjectModel> objects;
  for (const auto& cloth : layout.cloths) {
    const auto model = run.models.find(cloth);
    if (model == run.models.end())
      throw InputError(run.dir + "/models/" + cloth + ".json",
                       "missing: the BOP export needs the photo-model of every cloth (its S_in "
                       "points are the BOP object model)");
    objects.push_back(MakeObjectModel(model->second, run.dir + "/models/" + cloth + ".json"));
  }
  const RigCamera& left = run.rig->left;
  const PinholeCamera& cam = left.camera;

  BopExportSummary summary;
  summary.dataset = dataset;
  const fs::path root = fs::path(out_dir) / dataset;
  const fs::path results_dir = fs::path(out_dir) / "results";
  summary.dataset_dir = root.string();
  summary.results_dir = results_dir.string();
  MakeDirectory(root / "models");
  MakeDirectory(root / "models_eval");
  MakeDirectory(results_dir);

  // Objects: the same points as models/ and models_eval/ (the toolkit's pose errors read the
  // latter; there is no finer mesh to decimate).
  OrderedJson models_info = OrderedJson::object();
  OrderedJson symmetric_ids = OrderedJson::array(), obj_ids = OrderedJson::array();
  for (size_t i = 0; i < objects.size(); ++i) {
    const int obj_id = static_cast<int>(i) + 1;
    const auto symmetries = DeclaredSymmetries(run.trials, layout.cloths[i]);
    models_info[std::to_string(obj_id)] = BopModelInfo(objects[i], symmetries);
    obj_ids.push_back(obj_id);
    if (!symmetries.turns_deg.empty()) symmetric_ids.push_back(obj_id);
    char name[32];
    std::snprintf(name, sizeof name, "obj_%06d.ply", obj_id);
    for (const char* folder : {"models", "models_eval"})
      WriteFile(root / folder / name, BopPlyText(objects[i]));
  }
  for (const char* folder : {"models", "models_eval"})
    WriteJson(root / folder / "models_info.json", models_info);

  // Scenes: camera, ground truth and its visibility, per image.
  OrderedJson targets = OrderedJson::array(), scene_ids = OrderedJson::array();
  const OrderedJson cam_k = {cam.fx, 0.0, cam.cx, 0.0, cam.fy, cam.cy, 0.0, 0.0, 1.0};
  for (const auto& scene : layout.scenes) {
    scene_ids.push_back(scene.scene_id);
    OrderedJson scene_camera = OrderedJson::object(), scene_gt = OrderedJson::object(),
                scene_gt_info = OrderedJson::object();
    for (const auto& image : layout.images) {
      if (image.scene_id != scene.scene_id) continue;
      const std::string key = std::to_string(image.im_id);
      scene_camera[key] = {{"cam_K", cam_k},
                           {"cam_R_w2c", RowMajor(left.camera_from_hand.linear())},
                           {"cam_t_w2c", Vector(left.camera_from_hand.translation())}};
      scene_gt[key] = OrderedJson::array();
      scene_gt_info[key] = OrderedJson::array();
      ++summary.images;
      if (!image.ground_truth) continue;
      ++summary.images_with_truth;
      const RigidTransform m = left.camera_from_hand * PoseToTransform(*image.ground_truth);
      scene_gt[key].push_back({{"cam_R_m2c", RowMajor(m.linear())},
                               {"cam_t_m2c", Vector(m.translation())},
                               {"obj_id", image.obj_id}});
      scene_gt_info[key].push_back(
          {{"visib_fract", VisibleFraction(objects[static_cast<size_t>(image.obj_id - 1)], m, cam)}});
      targets.push_back({{"im_id", image.im_id},
                         {"inst_count", 1},
                         {"obj_id", image.obj_id},
                         {"scene_id", image.scene_id}});
    }
    char folder[32];
    std::snprintf(folder, sizeof folder, "%06d", scene.scene_id);
    const fs::path dir = root / "test" / folder;
    MakeDirectory(dir);
    WriteJson(dir / "scene_camera.json", scene_camera);
    WriteJson(dir / "scene_gt.json", scene_gt);
    WriteJson(dir / "scene_gt_info.json", scene_gt_info);
  }
  WriteJson(root / "test_targets_bop19.json", targets);
  WriteJson(root / "camera.json", OrderedJson{{"cx", cam.cx},
                                              {"cy", cam.cy},
                                              {"fx", cam.fx},
                                              {"fy", cam.fy},
                                              {"height", cam.height},
                                              {"width", cam.width}});
  WriteJson(root / "dataset_params.json",
            OrderedJson{{"name", dataset},
                        {"split", kBopSplit},
                        {"obj_ids", obj_ids},
                        {"symmetric_obj_ids", symmetric_ids},
                        {"scene_ids", scene_ids},
                        {"im_size", {cam.width, cam.height}}});
  WriteFile(root / "frames.csv", BopFramesCsv(layout));

  // Results.
  RemoveStaleResults(results_dir);
  std::ostringstream index;
  index << "file,setting,trial,estimates\n";
  for (const auto& file : MakeBopResults(layout, run.trials, left.camera_from_hand, dataset)) {
    index << (file.estimates.empty() ? "" : file.name) << "," << CsvField(file.setting) << ","
          << (file.trial ? std::to_string(*file.trial) : "best") << "," << file.estimates.size()
          << "\n";
    if (file.estimates.empty()) {
      summary.empty_files.push_back(file.name);
      continue;
    }
    WriteFile(results_dir / file.name, BopResultsCsv(file.estimates));
    summary.result_files.push_back(file.name);
  }
  WriteFile(fs::path(out_dir) / "result_files.csv", index.str());
  return summary;
}

}  // namespace photomodel

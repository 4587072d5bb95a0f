#include "reports/bop_layout.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "reports/table.h"
#include "reports/trial_groups.h"

namespace photomodel {
namespace {

bool SameFrame(const BopImage& image, const TrialRecord& t) {
  return image.cloth == t.cloth && image.light_source == t.light_source &&
         SameLux(image.lux, t.lux) && image.repeat == t.repeat;
}

}  // namespace

BopLayout MakeBopLayout(const std::vector<TrialRecord>& trials) {
  BopLayout layout;
  layout.cloths = Cloths(trials);
  for (const auto& light : LightSources(trials))
    for (double lux : LuxLevels(trials))
      if (std::any_of(trials.begin(), trials.end(), [&](const TrialRecord& t) {
            return t.light_source == light && SameLux(t.lux, lux);
          }))
        layout.scenes.push_back({static_cast<int>(layout.scenes.size()) + 1, light, lux});

  // Frames by (cloth, light, repeat), then the lux compared with SameLux: one pass, no quadratic
  // search over a large run's thousands of frames.
  std::map<std::tuple<std::string, std::string, int>, std::vector<size_t>> frames;
  for (const auto& t : trials) {
    auto& candidates = frames[{t.cloth, t.light_source, t.repeat}];
    const auto found = std::find_if(candidates.begin(), candidates.end(),
                                    [&](size_t i) { return SameFrame(layout.images[i], t); });
    size_t index = found == candidates.end() ? layout.images.size() : *found;
    if (found == candidates.end()) {
      BopImage made;
      made.cloth = t.cloth;
      made.light_source = t.light_source;
      made.lux = t.lux;
      made.repeat = t.repeat;
      made.obj_id = static_cast<int>(std::find(layout.cloths.begin(), layout.cloths.end(),
                                               t.cloth) - layout.cloths.begin()) + 1;
      for (const auto& s : layout.scenes)
        if (s.light_source == t.light_source && SameLux(s.lux, t.lux)) made.scene_id = s.scene_id;
      layout.images.push_back(made);
      candidates.push_back(index);
    }
    BopImage& image = layout.images[index];
    image.trials.push_back(&t);
    if (!image.ground_truth && t.ground_truth) image.ground_truth = t.ground_truth;
  }

  std::sort(layout.images.begin(), layout.images.end(), [](const BopImage& a, const BopImage& b) {
    if (a.scene_id != b.scene_id) return a.scene_id < b.scene_id;
    if (a.obj_id != b.obj_id) return a.obj_id < b.obj_id;
    return a.repeat < b.repeat;
  });
  for (size_t i = 0; i < layout.images.size(); ++i)
    layout.images[i].im_id =
        i > 0 && layout.images[i - 1].scene_id == layout.images[i].scene_id
            ? layout.images[i - 1].im_id + 1
            : 0;
  return layout;
}

std::string BopFramesCsv(const BopLayout& layout) {
  std::ostringstream out;
  out << "scene_id,im_id,obj_id,cloth,light_source,lux,repeat,ground_truth\n";
  for (const auto& i : layout.images)
    out << i.scene_id << "," << i.im_id << "," << i.obj_id << "," << CsvField(i.cloth) << ","
        << CsvField(i.light_source) << "," << ExactNumber(i.lux) << "," << i.repeat << ","
        << (i.ground_truth ? "yes" : "no") << "\n";
  return out.str();
}

}  // namespace photomodel

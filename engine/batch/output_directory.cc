#include "engine/batch/output_directory.h"

#include <filesystem>

#include "engine/batch/run_lock.h"
#include "engine/error.h"
#include "engine/json_reader.h"

namespace photomodel {
namespace {

namespace fs = std::filesystem;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// The manifest's top-level keys, or null when there is none or it does not parse.
Json ManifestOf(const std::string& dir) {
  const fs::path path = fs::path(dir) / "manifest.json";
  if (!Exists(path)) return nullptr;
  try {
    return ReadJsonFile(path.string(), InputKind::kManifest);
  } catch (const InputError&) {
    return nullptr;
  }
}

bool IsKind(const std::string& dir, OutputKind kind) {
  const fs::path d(dir);
  switch (kind) {
    case OutputKind::kDataset: {
      const Json m = ManifestOf(dir);
      return m.is_object() && m.contains("frames") && !m.contains("spec_hash");
    }
    case OutputKind::kScene:
      return Exists(d / "truth.json") && Exists(d / "rig.json") && Exists(d / "left.png");
    case OutputKind::kReport:
      return Exists(d / "index.html") || Exists(d / "report.md");
  }
  return false;
}

const char* KindName(OutputKind kind) {
  switch (kind) {
    case OutputKind::kDataset: return "dataset";
    case OutputKind::kScene: return "rendered scene";
    case OutputKind::kReport: return "report";
  }
  return "?";
}

}  // namespace

bool IsRunDirectory(const std::string& dir) {
  const fs::path d(dir);
  if (Exists(d / "spec.resolved.json") || Exists(d / kRunLockName)) return true;
  const Json m = ManifestOf(dir);
  return m.is_object() && m.contains("spec_hash");
}

void RequireOwnOutput(const std::string& dir, OutputKind kind, bool same_kind_ok, bool overwrite,
                      const std::string& command) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  if (IsRunDirectory(dir))
    throw InputError(dir, std::string("is a run directory; photomodel ") + command +
                              " never writes into one (choose another output directory)");
  if (overwrite || (same_kind_ok && IsKind(dir, kind))) return;
  const std::string holds = IsKind(dir, OutputKind::kDataset) ? "a dataset"
                            : IsKind(dir, OutputKind::kScene) ? "a rendered scene"
                            : IsKind(dir, OutputKind::kReport) ? "a report"
                                                               : "other files";
  throw InputError(dir, "exists and is not empty (it holds " + holds + ", expected " +
                            (same_kind_ok ? std::string("nothing or a ") + KindName(kind)
                                          : std::string("nothing")) +
                            "); use --overwrite to write into it anyway, or choose another");
}

}  // namespace photomodel

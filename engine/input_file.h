// The one gate every input file passes before it is read: it must be a regular file (a FIFO would
// block, a device such as /dev/zero never ends, a directory is a mistake) and not larger than the
// cap of its kind, so that no input can exhaust memory or hang a command (docs/formats.md).
#pragma once

#include <cstdint>
#include <string>

namespace photomodel {

enum class InputKind {
  kSpec,      // experiment specs, options files
  kManifest,  // dataset manifests, run manifests, capture plans
  kRig,       // rigs, model cameras, arm configurations
  kModel,     // photo-models
  kImage,     // frame and model images (the pixel count has its own cap: kMaxImagePixels)
  kJson,      // other JSON: distributions, status, views
  kTrialLog,  // trials.jsonl
  kText,      // tabulated spectra and other text tables
};

// The cap in bytes and its name in messages ("experiment spec").
uint64_t MaxInputBytes(InputKind kind);
const char* InputKindName(InputKind kind);

// Throws InputError naming `path` unless it is a regular file within the cap of `kind`; returns
// its size. Never blocks (a FIFO is recognised without opening it for reading).
uint64_t RequireRegularInput(const std::string& path, InputKind kind);

// The whole file, after RequireRegularInput. Throws InputError when it cannot be opened.
std::string ReadInputFile(const std::string& path, InputKind kind);

}  // namespace photomodel

// Procedural cloth textures from a ClothSpec: the garment outline (alpha), body and trim colours,
// the pattern, then the logos/patches on top. Deterministic (a "print" draws its blobs from an Rng
// seeded by the cloth id). 1 mm per texel.
#pragma once

#include "datasets/cloth_spec.h"
#include "engine/ideal_renderer.h"

namespace photomodel {

// RGBA texture (sRGB colours, alpha 255 on the cloth) at 1 mm per texel, with a margin of
// transparent texels around the garment.
PlanarCloth GenerateClothTexture(const ClothSpec& spec);

}  // namespace photomodel

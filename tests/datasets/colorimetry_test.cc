#include "datasets/colorimetry.h"

#include <gtest/gtest.h>

#include "datasets/illuminant.h"
#include "datasets/reflectance_basis.h"
#include "engine/error.h"

namespace photomodel {
namespace {

struct CheckValue {
  const char* name;
  double x, y;
};

// shared/data/SOURCES.md (copied into datasets/spectra/SOURCES.md).
const CheckValue kCheckValues[] = {
    {"A", 0.4476, 0.4074},      {"D65", 0.3127, 0.3290},    {"FL2", 0.3721, 0.3751},
    {"FL7", 0.3129, 0.3292},    {"FL11", 0.3805, 0.3769},   {"LED-B1", 0.4560, 0.4078},
    {"LED-B3", 0.3756, 0.3723}, {"LED-B5", 0.3118, 0.3236},
};

TEST(ColorimetryTest, WhitePatchHasTheIlluminantsChromaticity) {
  for (const auto& c : kCheckValues) {
    // A perfect white patch lit at 700 lx: its reflected light in XYZ.
    const Spectrum irradiance = ScaleToLux(LoadIlluminant(c.name, "test"), 700.0);
    const Spectrum reflected = irradiance * Spectrum::Constant(1.0);
    const Eigen::Vector2d xy = Chromaticity(SpectrumToXyz(reflected));
    EXPECT_NEAR(xy.x(), c.x, 0.005) << c.name;
    EXPECT_NEAR(xy.y(), c.y, 0.005) << c.name;
    // Much tighter in fact: the check values were computed the same way.
    EXPECT_NEAR(xy.x(), c.x, 0.0005) << c.name;
    EXPECT_NEAR(xy.y(), c.y, 0.0005) << c.name;
  }
}

TEST(ColorimetryTest, EveryBuiltinIlluminantLoadsAndScalesToLux) {
  for (const auto& name : BuiltinIlluminantNames()) {
    const Spectrum e = ScaleToLux(LoadIlluminant(name, "test"), 1234.0);
    EXPECT_NEAR(IlluminanceLux(e), 1234.0, 1e-6) << name;
  }
}

TEST(ColorimetryTest, UnknownIlluminantSuggestsTheNearestName) {
  try {
    LoadIlluminant("FL12x", "spec.json: lights.fluorescent.spd");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"FL12\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lights.fluorescent.spd"), std::string::npos);
  }
}

TEST(ColorimetryTest, DefaultLightSourceSpectra) {
  EXPECT_EQ(DefaultSpdForLightSource("fluorescent"), "FL11");
  EXPECT_EQ(DefaultSpdForLightSource("led"), "LED-B3");
}

TEST(ReflectanceBasisTest, TextureColoursRoundTripThroughReflectance) {
  const ReflectanceBasis& basis = ReflectanceBasis::Default();
  // Moderate colours (inside what a 3-function smooth reflectance can make) come back exactly.
  for (const Eigen::Vector3d& rgb :
       {Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.4, 0.2, 0.1),
        Eigen::Vector3d(0.1, 0.3, 0.15), Eigen::Vector3d(0.15, 0.2, 0.45)}) {
    const Spectrum r = basis.FromLinearSrgb(rgb);
    EXPECT_LT((basis.ToLinearSrgb(r) - rgb).norm(), 0.01) << rgb.transpose();
    for (int i = 0; i < kSpectrumSamples; ++i) {
      EXPECT_GE(r[i], 0.0);
      EXPECT_LE(r[i], 1.0);
    }
  }
  // A grey is spectrally flat-ish (no fake spikes).
  const Spectrum grey = basis.FromLinearSrgb(Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_LT(grey.Max(), 0.8);
}

}  // namespace
}  // namespace photomodel

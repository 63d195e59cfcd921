// Hostile pbrt input: truncated and mutated scenes must load or fail with a SceneError, never
// crash, hang or throw anything else (the fuzzer does the same at scale).

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "radiant/import/pbrt/importer.h"
#include "radiant/scene/scene_error.h"

namespace radiant {
namespace {

const std::string kSeed = R"(Integrator "path" "integer maxdepth" [ 5 ]
Transform [ 1 0 0 0 0 1 0 0 0 0 -1 0 0 -1 6.8 1 ]
Sampler "sobol" "integer pixelsamples" 4
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 24 ]
Camera "perspective" "float fov" [ 19.5 ]
WorldBegin
MakeNamedMaterial "m" "string type" [ "conductor" ] "spectrum eta" "metal-Au-eta" "float roughness" 0.1
Texture "t" "spectrum" "checkerboard"
AttributeBegin
  Translate 0 1 0 Rotate 30 0 1 0 Scale 1 2 1
  NamedMaterial "m"
  Shape "trianglemesh" "point3 P" [ -1 0 -1 -1 0 1 1 0 1 1 0 -1 ] "normal N" [ 0 1 0 0 1 0 0 1 0 0 1 0 ]
    "point2 uv" [ 0 0 1 0 1 1 0 1 ] "integer indices" [ 0 1 2 0 2 3 ]
AttributeEnd
ObjectBegin "o"
  Material "coateddiffuse" "rgb reflectance" [ .5 .2 .1 ]
  Shape "sphere" "float radius" 0.5
ObjectEnd
ObjectInstance "o"
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 17 12 4 ] "bool twosided" true
  ReverseOrientation
  Shape "bilinearmesh" "point3 P" [ 0 2 0 1 2 0 0 2 1 1 2 1 ]
AttributeEnd
LightSource "spot" "point3 from" [0 3 0] "point3 to" [0 0 0] "float coneangle" 20
LightSource "infinite" "rgb L" [ 0.1 0.1 0.1 ]
Shape "disk" "float radius" 2 "float innerradius" 0.5
Shape "cylinder" "float zmin" -1 "float zmax" 1
)";

// A small deterministic generator (xorshift) so that every run tries the same inputs.
struct Rng {
  std::uint64_t s = 0x9e3779b97f4a7c15ull;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(next() % n); }
};

// Loads or throws SceneError; anything else fails the test.
void expect_load_or_scene_error(const std::string& text) {
  try {
    import_pbrt(text, "fuzz.pbrt", "");
  } catch (const SceneError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected " << typeid(e).name() << ": " << e.what() << "\ninput:\n" << text;
  }
}

TEST(PbrtRobustness, TheSeedLoads) {
  const PbrtImport r = import_pbrt(kSeed, "seed.pbrt", "");
  EXPECT_EQ(r.scene.meshes.size(), 5u);
  EXPECT_EQ(r.scene.lights.size(), 3u);  // spot, environment, the area light
}

TEST(PbrtRobustness, EveryTruncation) {
  for (std::size_t n = 0; n < kSeed.size(); n += 3) expect_load_or_scene_error(kSeed.substr(0, n));
}

TEST(PbrtRobustness, RandomMutations) {
  const std::string pieces[] = {"[", "]", "\"", "#", "-", "1e38", "0", "-0", "1e-38", "nan", "\"float radius\"",
                                "\"integer indices\" [ 9 ]", "AttributeEnd", "ObjectEnd", "WorldBegin",
                                "\"point3 P\" [ 1 ]", "Include \"/dev/zero\"", "Shape \"plymesh\" \"string filename\" \"/dev/zero\"",
                                "Scale 0 1 1", "Scale 1e30 1e30 1e30", "Transform [0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0]",
                                "ReverseOrientation", "\"bool twosided\" \"maybe\"", "\n", " "};
  // RADIANT_PBRT_MUTATIONS=N runs N mutations instead of the quick default (for long runs,
  // under sanitizers); RADIANT_PBRT_SEED picks another sequence.
  const char* count = std::getenv("RADIANT_PBRT_MUTATIONS");
  const char* seed = std::getenv("RADIANT_PBRT_SEED");
  const long mutations = count ? std::strtol(count, nullptr, 10) : 1500;
  Rng rng;
  if (seed) rng.s ^= std::strtoull(seed, nullptr, 10) * 0x2545f4914f6cdd1dull;
  if (rng.s == 0) rng.s = 1;
  for (long i = 0; i < mutations; ++i) {
    std::string text = kSeed;
    const int edits = 1 + int(rng.below(4));
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng.below(text.size());
      switch (rng.below(3)) {
        case 0: text.erase(at, 1 + rng.below(8)); break;
        case 1: text.insert(at, pieces[rng.below(std::size(pieces))]); break;
        default: text[at] = static_cast<char>(rng.below(256)); break;
      }
    }
    expect_load_or_scene_error(text);
  }
}

}  // namespace
}  // namespace radiant

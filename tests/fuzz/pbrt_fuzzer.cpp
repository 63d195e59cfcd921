// libFuzzer target for the pbrt-v4 importer (load_pbrt_text). The bytes are the .pbrt text;
// Include, Import and PLY file names resolve against an empty folder. As for the JSON loader,
// SceneError is the only accepted failure and a loaded scene must pass check_scene.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/scene/scene_error.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  radiant::fuzz::silence_warnings();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return radiant::fuzz::run_text_loader(data, size, "fuzz.pbrt", radiant::load_pbrt_text);
}

// libFuzzer target for the Mitsuba 3 importer (load_mitsuba_text). The bytes are the XML text;
// included and mesh file names resolve against an empty folder. As for the JSON loader,
// SceneError is the only accepted failure and a loaded scene must pass check_scene.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "radiant/import/mitsuba/loader.h"
#include "radiant/scene/scene_error.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  radiant::fuzz::silence_warnings();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return radiant::fuzz::run_text_loader(data, size, "fuzz.xml", radiant::load_mitsuba_text);
}

// libFuzzer target for the JSON scene loader (load_scene_json). The bytes are the scene text;
// file names in it resolve against an empty folder, so mesh, patch and image references fail
// with their SceneError. SceneError is the loader's one documented failure: any other exception
// escapes, terminates the run and is recorded as a finding (docs/fuzzing.md).

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  radiant::fuzz::silence_warnings();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return radiant::fuzz::run_text_loader(data, size, "fuzz.json", radiant::load_scene_json);
}

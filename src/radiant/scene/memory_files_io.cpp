#include "radiant/scene/memory_files_io.h"

#include <assimp/MemoryIOWrapper.h>

#include <cstring>
#include <string_view>

namespace radiant {

namespace {
std::string_view without_folder(std::string_view name) {
  const auto slash = name.find_last_of("/\\");
  return slash == std::string_view::npos ? name : name.substr(slash + 1);
}
}  // namespace

const MemoryFile* MemoryFilesIO::find(const char* name) const {
  if (name == nullptr) return nullptr;
  const std::string_view wanted = without_folder(name);
  for (const MemoryFile& f : files_)
    if (without_folder(f.name) == wanted) return &f;
  return nullptr;
}

Assimp::IOStream* MemoryFilesIO::Open(const char* name, const char* mode) {
  // Read-only: importers never write, and a write must not pretend to succeed.
  if (mode != nullptr && (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')))
    return nullptr;
  const MemoryFile* f = find(name);
  if (f == nullptr) return nullptr;
  // An empty view may have no data pointer, which the stream would hand to memcpy.
  static const std::uint8_t kNothing = 0;
  const auto* bytes = f->bytes.empty() ? &kNothing : reinterpret_cast<const std::uint8_t*>(f->bytes.data());
  return new Assimp::MemoryIOStream(bytes, f->bytes.size());
}

void MemoryFilesIO::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace radiant

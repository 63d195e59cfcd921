#include "radiant/import/mesh/memory_files_io.h"

#include <assimp/MemoryIOWrapper.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "radiant/util/regular_file.h"

namespace radiant {

namespace {

std::string_view without_folder(std::string_view name) {
  const auto slash = name.find_last_of("/\\");
  return slash == std::string_view::npos ? name : name.substr(slash + 1);
}

bool is_mtl(std::string_view name) {
  if (name.size() < 4) return false;
  std::string ext(name.substr(name.size() - 4));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".mtl";
}

bool read_only(const char* mode) {
  return mode == nullptr || !(std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+'));
}

// A stream that owns a copy of `text`.
Assimp::IOStream* owned_stream(const std::string& text) {
  auto* bytes = new std::uint8_t[text.size() + 1];  // never zero-sized, never null
  std::memcpy(bytes, text.data(), text.size());
  return new Assimp::MemoryIOStream(bytes, text.size(), true);
}

}  // namespace

std::string too_large_for_mesh(std::uintmax_t size) {
  return "the file is " + std::to_string(size >> 20) + " MiB; meshes are read from files of at most " +
         std::to_string(kMaxMeshFileBytes >> 20) + " MiB";
}

std::string without_statements_before_newmtl(std::string_view mtl) {
  std::size_t at = 0;
  while (at < mtl.size()) {
    std::size_t end = mtl.find('\n', at);
    if (end == std::string_view::npos) end = mtl.size();
    std::string_view line = mtl.substr(at, end - at);
    const auto first = line.find_first_not_of(" \t\r");
    line = first == std::string_view::npos ? std::string_view() : line.substr(first);
    if (line.substr(0, 6) == "newmtl") return std::string(mtl.substr(at));
    at = end + 1;
  }
  return "";  // no material at all
}

const MemoryFile* MemoryFilesIO::find(const char* name) const {
  if (name == nullptr) return nullptr;
  const std::string_view wanted = without_folder(name);
  for (const MemoryFile& f : files_)
    if (without_folder(f.name) == wanted) return &f;
  return nullptr;
}

Assimp::IOStream* MemoryFilesIO::Open(const char* name, const char* mode) {
  // Read-only: importers never write, and a write must not pretend to succeed.
  if (!read_only(mode)) return nullptr;
  const MemoryFile* f = find(name);
  if (f == nullptr) return nullptr;
  if (is_mtl(f->name)) return owned_stream(without_statements_before_newmtl(f->bytes));
  // An empty view may have no data pointer, which the stream would hand to memcpy.
  static const std::uint8_t kNothing = 0;
  const auto* bytes = f->bytes.empty() ? &kNothing : reinterpret_cast<const std::uint8_t*>(f->bytes.data());
  return new Assimp::MemoryIOStream(bytes, f->bytes.size());
}

void MemoryFilesIO::Close(Assimp::IOStream* stream) { delete stream; }

namespace {
// assimp's OBJ and glTF readers put the mesh's folder before every name they open, absolute
// ones too ("scene//abs/x.mtl"): the absolute name is the one meant.
std::string meant(const char* name) {
  const std::string s = name;
  const std::size_t glued = s.find("//");
  return glued != std::string::npos && glued > 0 ? s.substr(glued + 1) : s;
}
}  // namespace

bool CheckedDiskIO::allowed(const std::string& meant_name) const {
  if (!refusal_.empty()) return false;
  const char* name = meant_name.c_str();
  try {
    access_.check(name);  // before anything is learnt of the file
  } catch (const std::runtime_error& e) {
    refusal_ = std::string(name) + ": " + e.what();
    return false;
  }
  try {
    require_regular_file(name);  // by status: a FIFO is refused without being opened
  } catch (const std::runtime_error& e) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(name, ec))) {
      refusal_ = std::string(name) + ": " + e.what();
    } else if (std::find(missing_.begin(), missing_.end(), name) == missing_.end()) {
      missing_.emplace_back(name);
    }
    return false;
  }
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(name, ec); !ec && size > kMaxMeshFileBytes) {
    refusal_ = std::string(name) + ": " + too_large_for_mesh(size);
    return false;
  }
  return true;
}

bool CheckedDiskIO::Exists(const char* name) const { return name != nullptr && allowed(meant(name)); }

Assimp::IOStream* CheckedDiskIO::Open(const char* raw_name, const char* mode) {
  if (raw_name == nullptr || !read_only(mode)) return nullptr;
  const std::string meant_name = meant(raw_name);
  if (!allowed(meant_name)) return nullptr;
  const char* name = meant_name.c_str();
  if (std::find(opened_.begin(), opened_.end(), name) == opened_.end()) opened_.emplace_back(name);
  if (!is_mtl(name)) return DefaultIOSystem::Open(name, mode);
  std::unique_ptr<Assimp::IOStream> file(DefaultIOSystem::Open(name, mode));
  if (!file) return nullptr;
  std::string text(file->FileSize(), '\0');
  text.resize(text.empty() ? 0 : file->Read(text.data(), 1, text.size()));
  return owned_stream(without_statements_before_newmtl(text));
}

void CheckedDiskIO::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace radiant

#pragma once
// The assimp IOSystems of the mesh loader (internal to mesh_file.cpp; include only where
// assimp's headers are wanted). MemoryFilesIO serves files held in memory, so that
// load_mesh_memory() reads a mesh and the files it names (an OBJ's MTL library) without
// touching the disk; CheckedDiskIO reads from disk, and refuses what it must not open. Both serve MTL files without the statements
// that come before their first newmtl: assimp 5.2 applies some of those (an 'a' line) to a
// material that does not exist yet and crashes writing through a null pointer, and no
// material could have them anyway.

#include <assimp/DefaultIOSystem.h>
#include <assimp/IOSystem.hpp>

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "radiant/import/common/file_access.h"

#include "radiant/import/mesh/mesh_file.h"

namespace radiant {

// Why a file of `size` bytes is not read as a mesh (larger than kMaxMeshFileBytes).
std::string too_large_for_mesh(std::uintmax_t size);

// The MTL text without the statement lines before its first newmtl line.
std::string without_statements_before_newmtl(std::string_view mtl);

class MemoryFilesIO : public Assimp::IOSystem {
 public:
  // The files must outlive this object; they are found by name without the folder, since
  // importers prefix the names they open with the mesh file's folder in their own ways.
  explicit MemoryFilesIO(std::span<const MemoryFile> files) : files_(files) {}

  bool Exists(const char* name) const override { return find(name) != nullptr; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* name, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;

 private:
  const MemoryFile* find(const char* name) const;

  std::span<const MemoryFile> files_;
};

// Opens only regular files of at most kMaxMeshFileBytes that `access` allows. A file it refuses
// ends the import: assimp goes on without a file it cannot open (an OBJ without its MTL
// library), so the refusal is kept for the loader to raise once assimp returns. A file that
// does not exist is only noted, as assimp goes on without it.
class CheckedDiskIO : public Assimp::DefaultIOSystem {
 public:
  explicit CheckedDiskIO(FileAccess access) : access_(std::move(access)) {}

  // By the file's status, never by opening it (assimp's default opens it, and opening a FIFO
  // waits for a writer for ever); a file the access forbids or that is not regular is refused
  // here already, so that it is never opened.
  bool Exists(const char* name) const override;
  Assimp::IOStream* Open(const char* name, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;

  const std::string& refusal() const { return refusal_; }  // "NAME: why", empty if none
  const std::vector<std::string>& opened() const { return opened_; }
  const std::vector<std::string>& missing() const { return missing_; }

 private:
  // Whether `name` (as meant: see meant() in the .cpp) may be opened; records why not (a
  // refusal, or a missing file).
  bool allowed(const std::string& name) const;

  FileAccess access_;
  mutable std::string refusal_;
  std::vector<std::string> opened_;
  mutable std::vector<std::string> missing_;
};

}  // namespace radiant

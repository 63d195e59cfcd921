#pragma once
// An assimp IOSystem that serves files held in memory, so that load_mesh_memory() reads a mesh
// and the files it names (an OBJ's MTL library) without touching the disk. Internal to
// mesh_file.cpp; include only where assimp's headers are wanted.

#include <assimp/IOSystem.hpp>

#include <span>

#include "radiant/scene/mesh_file.h"

namespace radiant {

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

}  // namespace radiant

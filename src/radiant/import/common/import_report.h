#pragma once
// What an import met and could not honour or had to change, handed back to whoever asked for
// the import. The library prints nothing: the `radiant` command prints each warning as one line
// on stderr; a program using the library decides for itself.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "radiant/import/common/file_access.h"
#include "radiant/util/short_message.h"

namespace radiant {

class ImportReport {
 public:
  // A warning about one file that stands alone: "file: what".
  void warn(const std::string& file, const std::string& what) { warnings_.push_back(short_message(file + ": " + what)); }
  // A feature of the file's format that was ignored or approximated. Features are counted, so
  // that a scene using one a thousand times makes one entry, and said together by summarize().
  void count(const std::string& feature) { ++counts_[feature]; }
  // Says the count in one warning, "file: heading: A (x2), B", features in alphabetical order;
  // nothing if nothing was counted. Called once, when an import ends.
  void summarize(const std::string& file, const std::string& heading);

  // Called before the import reads a file (the scene, what it includes, its meshes and maps):
  // refuses one the access forbids (SceneError naming the path), and records the rest, so that
  // the caller can tell its inputs: a command must not write its outputs over them.
  void read_file(const std::string& path);
  const std::vector<std::string>& files_read() const { return files_read_; }
  // The files read that lie outside `folder` (canonical), each once, in the order first read.
  std::vector<std::string> files_read_outside(const std::filesystem::path& folder) const;

  // The files this import may read; an importer that makes a report of its own passes it on.
  void set_access(FileAccess access) { access_ = std::move(access); }
  const FileAccess& access() const { return access_; }

  // Adds another report's warnings and files after these, and its counts to these.
  void append(const ImportReport& other);

  bool empty() const { return warnings_.empty() && counts_.empty(); }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Every feature counted, with its count.
  const std::map<std::string, int>& counts() const { return counts_; }

 private:
  std::vector<std::string> warnings_;
  std::map<std::string, int> counts_;
  std::vector<std::string> files_read_;
  FileAccess access_;
};

}  // namespace radiant

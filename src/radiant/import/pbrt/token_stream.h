#pragma once
// The tokens of a pbrt scene and of the files it includes, as one stream with one token of
// lookahead. `Include`/`Import` push a file; its tokens come next, then the includer's resume.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radiant/import/common/file_access.h"
#include "radiant/import/pbrt/tokenizer.h"

namespace radiant {

class PbrtTokenStream {
 public:
  // Nesting deeper than this is taken for an include cycle.
  static constexpr int kMaxIncludeDepth = 32;

  // Include reads only the files `access` allows.
  PbrtTokenStream(std::string text, std::string source_name, FileAccess access = {});

  // Reads the file (relative to base_dir unless absolute) and continues with its tokens.
  // Throws SceneError at `from` if it cannot be read, is refused, or nests too deep.
  void include(const std::string& file, const std::string& base_dir, const PbrtPlace& from);

  const PbrtToken* peek();
  std::optional<PbrtToken> next();

  // Every file Include has read, in order.
  std::vector<std::string> included_files() const {
    return names_.size() > 1 ? std::vector<std::string>(names_.begin() + 1, names_.end()) : std::vector<std::string>{};
  }

 private:
  void fill();
  std::deque<std::string> names_;  // stable addresses for PbrtPlace::file; [1...]: included files
  std::vector<std::unique_ptr<PbrtTokenizer>> files_;
  std::optional<PbrtToken> lookahead_;
  FileAccess access_;
};

}  // namespace radiant

#include "radiant/import/pbrt/token_stream.h"

#include <filesystem>

#include "radiant/import/common/scene_text.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

PbrtTokenStream::PbrtTokenStream(std::string text, std::string source_name, FileAccess access)
    : access_(std::move(access)) {
  names_.push_back(std::move(source_name));
  files_.push_back(std::make_unique<PbrtTokenizer>(std::move(text), &names_.back()));
}

void PbrtTokenStream::include(const std::string& file, const std::string& base_dir, const PbrtPlace& from) {
  if (static_cast<int>(files_.size()) > kMaxIncludeDepth)
    throw SceneError(from.str(), "", "Include nests deeper than " + std::to_string(kMaxIncludeDepth) +
                                         " files (an include cycle?)");
  std::filesystem::path path(file);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  std::string text;
  try {
    access_.check(path.string());
    text = read_text_file(path.string());
  } catch (const std::runtime_error& e) {
    throw SceneError(from.str(), "", "cannot open included file " + path.string() + ": " + e.what());
  }
  // The lookahead (if any) belongs to the includer: it must come after the included tokens.
  if (lookahead_) throw SceneError(from.str(), "", "internal error: include with a pending token");
  names_.push_back(path.string());
  files_.push_back(std::make_unique<PbrtTokenizer>(text, &names_.back()));
}

void PbrtTokenStream::fill() {
  while (!lookahead_ && !files_.empty()) {
    lookahead_ = files_.back()->next();
    if (!lookahead_) {
      if (files_.size() == 1) return;  // keep the main file's tokenizer: its name stays valid
      files_.pop_back();
    }
  }
}

const PbrtToken* PbrtTokenStream::peek() {
  fill();
  return lookahead_ ? &*lookahead_ : nullptr;
}

std::optional<PbrtToken> PbrtTokenStream::next() {
  fill();
  std::optional<PbrtToken> t = std::move(lookahead_);
  lookahead_.reset();
  return t;
}

}  // namespace radiant

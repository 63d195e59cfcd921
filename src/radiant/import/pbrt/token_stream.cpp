#include "radiant/import/pbrt/token_stream.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "radiant/scene/scene_error.h"

namespace radiant {

PbrtTokenStream::PbrtTokenStream(std::string text, std::string source_name) {
  names_.push_back(std::move(source_name));
  files_.push_back(std::make_unique<PbrtTokenizer>(std::move(text), &names_.back()));
}

void PbrtTokenStream::include(const std::string& file, const std::string& base_dir, const PbrtPlace& from) {
  if (static_cast<int>(files_.size()) > kMaxIncludeDepth)
    throw SceneError(from.str(), "", "Include nests deeper than " + std::to_string(kMaxIncludeDepth) +
                                         " files (an include cycle?)");
  std::filesystem::path path(file);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  std::error_code ec;
  // Only regular files: a folder cannot be read and a device (/dev/zero) would never end.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SceneError(from.str(), "", "cannot include " + path.string() + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(from.str(), "", "cannot open included file " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(from.str(), "", "cannot read included file " + path.string());
  // The lookahead (if any) belongs to the includer: it must come after the included tokens.
  if (lookahead_) throw SceneError(from.str(), "", "internal error: include with a pending token");
  names_.push_back(path.string());
  files_.push_back(std::make_unique<PbrtTokenizer>(text.str(), &names_.back()));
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

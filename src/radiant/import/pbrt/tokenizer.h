#pragma once
// Splitting pbrt-v4 scene text into tokens: directive names, quoted strings, numbers and
// brackets, each with the file, line and column where it starts (for error messages).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace radiant {

// Where a token starts. `file` points at a name owned by whoever reads the files (the
// importer keeps every file name alive for the whole import).
struct PbrtPlace {
  const std::string* file = nullptr;
  int line = 1;
  int column = 1;  // counts bytes, from 1

  // "file:line:column", the prefix of every message about this place.
  std::string str() const;
};

enum class PbrtTokenKind { kIdentifier, kString, kNumber, kOpenBracket, kCloseBracket };

struct PbrtToken {
  PbrtTokenKind kind = PbrtTokenKind::kIdentifier;
  std::string text;  // strings without quotes and with escapes resolved; numbers as written
  double number = 0;  // kNumber only
  PbrtPlace place;
};

// Reads tokens one at a time from text it owns. Bad characters, unterminated strings and
// malformed or non-finite numbers throw SceneError naming file:line:column.
class PbrtTokenizer {
 public:
  PbrtTokenizer(std::string text, const std::string* file);

  // The next token, or nullopt at the end of the text.
  std::optional<PbrtToken> next();

 private:
  void skip_space_and_comments();
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void advance();
  PbrtPlace here() const { return {file_, line_, column_}; }
  PbrtToken read_string();
  PbrtToken read_number();
  PbrtToken read_identifier();

  std::string text_;
  const std::string* file_;
  std::size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

}  // namespace radiant

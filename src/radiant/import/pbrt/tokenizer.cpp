#include "radiant/import/pbrt/tokenizer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "radiant/import/common/excerpt.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

std::string PbrtPlace::str() const {
  return (file ? *file : std::string("<pbrt>")) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {

[[noreturn]] void fail(const PbrtPlace& place, const std::string& what) { throw SceneError(place.str(), "", what); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
// Characters that end a number or an identifier without belonging to it.
bool is_delimiter(char c) { return c == '\0' || is_space(c) || c == '[' || c == ']' || c == '"' || c == '#'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool starts_number(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", u);
  return buf;
}

}  // namespace

PbrtTokenizer::PbrtTokenizer(std::string text, const std::string* file) : text_(std::move(text)), file_(file) {}

void PbrtTokenizer::advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++pos_;
}

void PbrtTokenizer::skip_space_and_comments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (is_space(c)) {
      advance();
    } else if (c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    } else {
      return;
    }
  }
}

std::optional<PbrtToken> PbrtTokenizer::next() {
  skip_space_and_comments();
  if (pos_ >= text_.size()) return std::nullopt;
  const char c = peek();
  if (c == '[' || c == ']') {
    PbrtToken t{c == '[' ? PbrtTokenKind::kOpenBracket : PbrtTokenKind::kCloseBracket, std::string(1, c), 0, here()};
    advance();
    return t;
  }
  if (c == '"') return read_string();
  if (starts_number(c)) return read_number();
  if (is_letter(c)) return read_identifier();
  fail(here(), "unexpected character " + printable(c));
}

PbrtToken PbrtTokenizer::read_string() {
  PbrtToken t{PbrtTokenKind::kString, "", 0, here()};
  advance();  // the opening quote
  while (true) {
    if (pos_ >= text_.size() || peek() == '\n') fail(t.place, "unterminated string");
    const char c = peek();
    if (c == '"') {
      advance();
      return t;
    }
    if (c == '\\') {
      advance();
      if (pos_ >= text_.size()) fail(t.place, "unterminated string");
      const char e = peek();
      switch (e) {
        case 'n': t.text += '\n'; break;
        case 't': t.text += '\t'; break;
        case 'r': t.text += '\r'; break;
        case 'b': t.text += '\b'; break;
        case 'f': t.text += '\f'; break;
        case '\\': case '"': case '\'': t.text += e; break;
        default: fail(here(), "unknown escape sequence \\" + std::string(1, e) + " in string");
      }
      advance();
      continue;
    }
    t.text += c;
    advance();
  }
}

PbrtToken PbrtTokenizer::read_number() {
  PbrtToken t{PbrtTokenKind::kNumber, "", 0, here()};
  const std::size_t start = pos_;
  while (!is_delimiter(peek())) advance();
  t.text = text_.substr(start, pos_ - start);
  // from_chars takes no leading '+', which pbrt's files may have.
  const char* first = t.text.data();
  const char* last = first + t.text.size();
  if (first != last && *first == '+') ++first;
  double value = 0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) fail(t.place, "number " + t.text + " is out of range");
  if (ec != std::errc() || end != last) fail(t.place, "invalid number '" + excerpt(t.text) + "'");
  // The renderer works in single precision: a value that would become infinite is an error.
  if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max())
    fail(t.place, "number " + t.text + " is not finite in single precision");
  t.number = value;
  return t;
}

PbrtToken PbrtTokenizer::read_identifier() {
  PbrtToken t{PbrtTokenKind::kIdentifier, "", 0, here()};
  const std::size_t start = pos_;
  while (!is_delimiter(peek())) advance();
  t.text = text_.substr(start, pos_ - start);
  return t;
}

}  // namespace radiant

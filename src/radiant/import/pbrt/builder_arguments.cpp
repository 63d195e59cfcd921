#include "radiant/import/common/excerpt.h"
#include "radiant/import/pbrt/builder.h"


namespace radiant::pbrt {

// Reading the arguments of directives: strings, numbers, and "type name" parameter lists.

std::string Builder::read_string(const PbrtToken& directive) {
  auto t = tokens_.next();
  if (!t) fail(directive.place, directive.text + ": expected a string argument before the end of the file");
  if (t->kind != PbrtTokenKind::kString)
    fail(t->place, directive.text + ": expected a string argument, got " + describe(*t));
  return t->text;
}

std::vector<double> Builder::read_numbers(const PbrtToken& directive, std::size_t count) {
  std::vector<double> v;
  const PbrtToken* first = tokens_.peek();
  const bool bracketed = first && first->kind == PbrtTokenKind::kOpenBracket;
  if (bracketed) tokens_.next();
  while (v.size() < count) {
    auto t = tokens_.next();
    if (!t) fail(directive.place, directive.text + ": expected " + std::to_string(count) + " numbers");
    if (t->kind != PbrtTokenKind::kNumber)
      fail(t->place, directive.text + ": expected " + std::to_string(count) + " numbers, got " + describe(*t));
    v.push_back(t->number);
  }
  if (bracketed) {
    auto t = tokens_.next();
    if (!t || t->kind != PbrtTokenKind::kCloseBracket)
      fail(t ? t->place : directive.place, directive.text + ": expected ']' after " + std::to_string(count) + " numbers");
  }
  return v;
}

PbrtParam Builder::read_param(const PbrtToken& declaration) {
  PbrtParam p;
  p.place = declaration.place;
  // "type name", separated by white space.
  const std::string& s = declaration.text;
  const auto type_begin = s.find_first_not_of(" \t");
  const auto type_end = s.find_first_of(" \t", type_begin);
  const auto name_begin = type_end == std::string::npos ? type_end : s.find_first_not_of(" \t", type_end);
  const auto name_end = name_begin == std::string::npos ? name_begin : s.find_first_of(" \t", name_begin);
  if (type_begin == std::string::npos || name_begin == std::string::npos ||
      (name_end != std::string::npos && s.find_first_not_of(" \t", name_end) != std::string::npos))
    fail(p.place, "parameter declaration \"" + s + "\" is not of the form \"type name\"");
  p.type = s.substr(type_begin, type_end - type_begin);
  p.name = s.substr(name_begin, name_end == std::string::npos ? std::string::npos : name_end - name_begin);
  if (p.type == "normal3") p.type = "normal";
  if (pbrt_type_arity(p.type) == 0) fail(p.place, "unknown parameter type \"" + excerpt(p.type) + "\"");

  auto take = [&](const PbrtToken& v) {
    if (v.kind == PbrtTokenKind::kNumber) {
      p.numbers.push_back(v.number);
    } else if (v.kind == PbrtTokenKind::kString && p.type != "bool") {
      p.strings.push_back(v.text);
    } else if ((v.kind == PbrtTokenKind::kIdentifier || v.kind == PbrtTokenKind::kString) &&
               (v.text == "true" || v.text == "false")) {
      p.bools.push_back(v.text == "true");
    } else {
      fail(v.place, "parameter \"" + p.declaration() + "\": unexpected " + describe(v));
    }
  };
  auto value = tokens_.next();
  if (!value) fail(p.place, "parameter \"" + p.declaration() + "\" has no value");
  if (value->kind == PbrtTokenKind::kOpenBracket) {
    while (true) {
      auto v = tokens_.next();
      if (!v) fail(value->place, "parameter \"" + p.declaration() + "\": '[' is never closed");
      if (v->kind == PbrtTokenKind::kCloseBracket) break;
      take(*v);
    }
  } else {
    take(*value);
  }

  // The values must be of the kind the type says, in whole tuples.
  const bool numeric = p.type != "bool" && p.type != "string" && p.type != "texture" && p.type != "spectrum";
  const std::size_t kinds = (p.numbers.empty() ? 0 : 1) + (p.strings.empty() ? 0 : 1) + (p.bools.empty() ? 0 : 1);
  bool ok = kinds <= 1;
  if (numeric) ok = ok && p.strings.empty() && p.bools.empty() && p.numbers.size() % pbrt_type_arity(p.type) == 0;
  if (p.type == "bool") ok = ok && p.numbers.empty() && p.strings.empty();
  if (p.type == "string" || p.type == "texture") ok = ok && p.numbers.empty() && p.bools.empty();
  if (p.type == "spectrum") ok = ok && p.bools.empty() && p.numbers.size() % 2 == 0;
  if (!ok) fail(p.place, "parameter \"" + p.declaration() + "\": values do not fit type \"" + p.type + "\"");
  return p;
}

PbrtParams Builder::read_params() {
  PbrtParams params;
  while (const PbrtToken* t = tokens_.peek()) {
    if (t->kind != PbrtTokenKind::kString) break;
    const PbrtToken declaration = *tokens_.next();
    params.add(read_param(declaration));
  }
  return params;
}

}  // namespace radiant::pbrt

#pragma once
// A Mitsuba 3 XML document as a plain tree, read once by read_mitsuba_document(): every
// <include> spliced in where it stood, every <default> applied and removed, every $name in an
// attribute replaced. Each element remembers the file, line and column it came from, so the
// importer's checks fail with one line naming the place. Internal to the Mitsuba importer.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "radiant/import/common/file_access.h"

namespace radiant {

struct MitsubaElement {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<MitsubaElement> children;
  std::string file;  // the XML file it was read from (its folder resolves relative names)
  int line = 0, column = 0;
  // Set by whoever reads the element, so that what nobody read can be reported as unsupported.
  mutable bool used = false;

  const std::string* find_attribute(std::string_view name) const;
  // The attribute's value; fails naming the element if it is missing.
  const std::string& attribute(std::string_view name) const;
  std::string attribute_or(std::string_view name, std::string fallback) const;
  // "type" and "name" attributes, empty if absent.
  std::string type() const { return attribute_or("type", ""); }
  std::string name() const { return attribute_or("name", ""); }

  std::string where() const;     // "file:line:column"
  std::string describe() const;  // <shape type="obj">, <float name="fov">
  // Throws SceneError "file:line:column: <element>: what".
  [[noreturn]] void fail(const std::string& what) const;
};

struct MitsubaDocument {
  MitsubaElement root;  // the <scene> element
  int major_version = 3;
  std::vector<std::string> included_files;  // every <include> read, in order
  std::vector<std::string> search_dirs;     // every <path value>, in order
};

// Where Mitsuba looks for a relative file name: in the main scene's folder, then in the
// search folders that <path> elements added, then beside the file that names it. The first
// that exists; else the candidate in the scene's folder (for the message). Absolute names
// are themselves.
std::string mitsuba_lookup(const std::string& name, const std::string& base_dir,
                           const std::vector<std::string>& search_dirs, const std::string& naming_file);

// Limits that keep hostile input from exhausting the machine.
inline constexpr int kMaxMitsubaIncludeDepth = 16;
inline constexpr int kMaxMitsubaIncludes = 256;
inline constexpr int kMaxMitsubaNesting = 128;
inline constexpr std::size_t kMaxMitsubaElements = 1'000'000;

// Parses the text of a scene file (base_dir: its folder; empty: the working directory).
// <path value> adds a search folder (relative to base_dir; it must exist) for what follows
// it; <include filename> is looked up by mitsuba_lookup(). Files written for
// Mitsuba 0.x / 2.x (version < 3) get their camelCase parameter names converted as Mitsuba
// does ("toWorld" -> "to_world", "lookAt" -> "lookat").
// <include> reads only the files `access` allows.
MitsubaDocument read_mitsuba_document(const std::string& text, const std::string& source_name,
                                      const std::string& base_dir, const FileAccess& access = {});

// "file:line:column" for a 0-based byte offset into text (column counted in bytes, from 1).
std::string mitsuba_text_position(const std::string& file, const std::string& text, std::size_t offset);

}  // namespace radiant

#include "radiant/import/mitsuba/xml.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "radiant/import/common/excerpt.h"
#include "radiant/import/common/scene_text.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

const std::string* MitsubaElement::find_attribute(std::string_view name) const {
  for (const auto& [key, value] : attributes)
    if (key == name) return &value;
  return nullptr;
}

const std::string& MitsubaElement::attribute(std::string_view name) const {
  if (const std::string* v = find_attribute(name)) return *v;
  fail("missing attribute \"" + std::string(name) + "\"");
}

std::string MitsubaElement::attribute_or(std::string_view name, std::string fallback) const {
  const std::string* v = find_attribute(name);
  return v ? *v : fallback;
}

std::string MitsubaElement::where() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string MitsubaElement::describe() const {
  std::string s = "<" + excerpt(tag);
  for (const char* key : {"type", "name", "id"})
    if (const std::string* v = find_attribute(key)) s += std::string(" ") + key + "=\"" + excerpt(*v) + "\"";
  return s + ">";
}

void MitsubaElement::fail(const std::string& what) const { throw SceneError(where(), describe(), what); }

namespace {
// 1-based line and byte column of a 0-based byte offset.
std::pair<int, int> line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto begin = text.begin(), at = text.begin() + static_cast<std::ptrdiff_t>(offset);
  const auto line = 1 + std::count(begin, at, '\n');
  const auto line_start = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  const std::size_t column = line_start == std::string::npos ? offset + 1 : offset - line_start;
  return {static_cast<int>(std::min<std::ptrdiff_t>(line, 1 << 30)), static_cast<int>(std::min<std::size_t>(column, 1 << 30))};
}
}  // namespace

std::string mitsuba_text_position(const std::string& file, const std::string& text, std::size_t offset) {
  const auto [line, column] = line_and_column(text, offset);
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {

constexpr std::uintmax_t kMaxIncludedFileBytes = 64u << 20;
// What $name substitution may add to a document in all: a 400 KB <default> used 20000 times
// would otherwise grow past 6 GB from a 480 KB file.
constexpr std::size_t kMaxSubstitutedBytes = std::size_t(64) << 20;

// One XML file being converted: its name for messages, its text for line numbers, its folder
// for the files it includes.
struct Source {
  const std::string& name;
  const std::string& text;
  std::string dir;
  int major_version = 3;
};

// "major.minor.patch" (minor and patch optional) -> major; fails on anything else.
int parse_version(const std::string& version, const MitsubaElement& root) {
  int major = 0, parts = 0;
  std::size_t i = 0;
  while (true) {
    std::size_t digits = 0;
    int value = 0;
    while (i < version.size() && std::isdigit(static_cast<unsigned char>(version[i])) && digits < 6) {
      value = value * 10 + (version[i] - '0');
      ++i, ++digits;
    }
    if (digits == 0) root.fail("version \"" + version + "\" is not of the form 3.0.0");
    if (parts++ == 0) major = value;
    if (i == version.size()) break;
    if (version[i] != '.' || parts == 3) root.fail("version \"" + version + "\" is not of the form 3.0.0");
    ++i;
  }
  return major;
}

// Mitsuba 0.x names parameters in camelCase; Mitsuba 3 in snake_case ("toWorld" -> "to_world").
std::string snake_case(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (std::isupper(c)) {
      const unsigned char prev = i > 0 ? static_cast<unsigned char>(name[i - 1]) : 0;
      if (i > 0 && (std::islower(prev) || std::isdigit(prev))) out += '_';
      out += char(std::tolower(c));
    } else {
      out += char(c);
    }
  }
  return out;
}

void upgrade_from_version_0(MitsubaElement& e) {
  if (e.tag == "lookAt") e.tag = "lookat";
  for (auto& [key, value] : e.attributes)
    if (key == "name") value = snake_case(value);
  for (MitsubaElement& c : e.children) upgrade_from_version_0(c);
}

class DocumentReader {
 public:
  DocumentReader(const std::string& source_name, const std::string& base_dir, FileAccess access)
      : source_name_(source_name), base_dir_(base_dir), access_(std::move(access)) {}

  // Every file <include> has read, in order, and every search folder (handed over once,
  // after read()).
  std::vector<std::string> take_included() { return std::move(included_); }
  std::vector<std::string> take_search_dirs() { return std::move(search_dirs_); }

  // Marks a file as being read, so that including it again is a cycle.
  void enter(const std::filesystem::path& path) { stack_.push_back(canonical_key(path)); }

  // Parses one file's text and returns its root <scene> with everything under it converted.
  MitsubaElement read(const std::string& text, const std::string& name, const std::string& dir, int depth,
                      int& major_version) {
    pugi::xml_document doc;
    const pugi::xml_parse_result result = doc.load_buffer(text.data(), text.size(), pugi::parse_default);
    if (!result) {
      const std::size_t offset = result.offset < 0 ? 0 : static_cast<std::size_t>(result.offset);
      throw SceneError(mitsuba_text_position(name, text, offset), "",
                       std::string("invalid XML: ") + result.description());
    }
    const pugi::xml_node root = doc.document_element();
    Source source{name, text, dir};
    MitsubaElement scene = element_header(root, source);
    if (scene.tag != "scene") scene.fail("the root element must be <scene>");
    const std::string* version = scene.find_attribute("version");
    if (!version) scene.fail("missing attribute \"version\" (Mitsuba 3 scenes start <scene version=\"3.0.0\">)");
    source.major_version = major_version = parse_version(*version, scene);
    convert_children(root, source, 1, depth, scene.children);
    if (source.major_version < 2) upgrade_from_version_0(scene);
    return scene;
  }

 private:
  MitsubaElement element_header(const pugi::xml_node& node, const Source& source) {
    if (++elements_ > kMaxMitsubaElements)
      throw SceneError(source_name_, "", "more than " + std::to_string(kMaxMitsubaElements) + " XML elements");
    MitsubaElement e;
    e.tag = node.name();
    e.file = source.name;
    // pugixml gives the offset of the element's name; the place shown is its '<'.
    const std::ptrdiff_t offset = node.offset_debug() - 1;
    std::tie(e.line, e.column) = line_and_column(source.text, offset < 0 ? 0 : static_cast<std::size_t>(offset));
    for (const pugi::xml_attribute& a : node.attributes()) e.attributes.emplace_back(a.name(), a.value());
    for (auto& [key, value] : e.attributes) value = substitute(value, e);
    return e;
  }

  // Replaces $name (the longest run of letters, digits and '_') by the value of <default name>;
  // substituted text is not scanned again, so substitution cannot recurse.
  std::string substitute(const std::string& value, const MitsubaElement& e) {
    if (value.find('$') == std::string::npos) return value;
    std::string out;
    for (std::size_t i = 0; i < value.size();) {
      std::size_t j = i + 1;
      while (value[i] == '$' && j < value.size() &&
             (std::isalnum(static_cast<unsigned char>(value[j])) || value[j] == '_'))
        ++j;
      if (value[i] != '$' || j == i + 1) {
        out += value[i++];
        continue;
      }
      const std::string key = value.substr(i + 1, j - i - 1);
      const auto it = parameters_.find(key);
      if (it == parameters_.end()) e.fail("undefined parameter $" + key + " (no <default name=\"" + key + "\"> before it)");
      substituted_ += it->second.size();
      if (substituted_ > kMaxSubstitutedBytes)
        e.fail("$" + key + ": parameter substitution adds more than 64 MiB to the document in all");
      out += it->second;
      i = j;
    }
    return out;
  }

  void convert_children(const pugi::xml_node& parent, const Source& source, int nesting, int depth,
                        std::vector<MitsubaElement>& out) {
    for (const pugi::xml_node& node : parent.children()) {
      if (node.type() == pugi::node_pcdata || node.type() == pugi::node_cdata) {
        MitsubaElement here = element_header(parent, source);
        here.fail("unexpected text inside the element");
      }
      if (node.type() != pugi::node_element) continue;
      MitsubaElement e = element_header(node, source);
      if (nesting >= kMaxMitsubaNesting) e.fail("elements nested more than " + std::to_string(kMaxMitsubaNesting) + " deep");
      if (e.tag == "default") {
        // The first definition wins (Mitsuba: a default gives way to a value already set).
        parameters_.emplace(e.attribute("name"), e.attribute("value"));
      } else if (e.tag == "include") {
        include(e, source, depth, out);
      } else if (e.tag == "path") {
        add_search_dir(e);
      } else {
        convert_children(node, source, nesting + 1, depth, e.children);
        out.push_back(std::move(e));
      }
    }
  }

  void add_search_dir(const MitsubaElement& e) {
    std::filesystem::path dir(e.attribute("value"));
    if (dir.is_relative() && !base_dir_.empty()) dir = std::filesystem::path(base_dir_) / dir;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) e.fail("search folder " + excerpt(dir.string()) + " not found");
    if (search_dirs_.size() >= 64) e.fail("more than 64 <path> search folders");
    search_dirs_.push_back(dir.string());
  }

  void include(const MitsubaElement& e, const Source& source, int depth, std::vector<MitsubaElement>& out) {
    const std::filesystem::path path = mitsuba_lookup(e.attribute("filename"), base_dir_, search_dirs_, source.name);
    if (depth >= kMaxMitsubaIncludeDepth) e.fail("includes nested more than " + std::to_string(kMaxMitsubaIncludeDepth) + " deep");
    if (++includes_ > kMaxMitsubaIncludes) e.fail("more than " + std::to_string(kMaxMitsubaIncludes) + " includes");
    std::error_code ec;
    const std::string key = canonical_key(path);
    if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) e.fail("include cycle: " + path.string() + " includes itself");
    try {
      access_.check(path.string());  // before anything is learnt of the file
    } catch (const std::runtime_error& why) {
      e.fail("cannot open included file " + path.string() + ": " + why.what());
    }
    if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > kMaxIncludedFileBytes)
      e.fail("included file " + path.string() + " is larger than 64 MiB");
    std::string included_text;
    try {
      included_text = read_text_file(path.string());
    } catch (const std::runtime_error& why) {
      e.fail("cannot open included file " + path.string() + ": " + why.what());
    }
    // Each include is bounded, and so are all of them together (100 includes of one 50 MiB file
    // were 5 GB of parsing).
    included_bytes_ += included_text.size();
    if (included_bytes_ > kMaxSceneTextBytes)
      e.fail("the included files come to more than " + std::to_string(kMaxSceneTextBytes >> 20) + " MiB of text");
    const std::string included_name = path.string();
    included_.push_back(included_name);
    stack_.push_back(key);
    int version = 3;
    MitsubaElement scene = read(included_text, included_name, path.parent_path().string(), depth + 1, version);
    stack_.pop_back();
    for (MitsubaElement& c : scene.children) out.push_back(std::move(c));
  }

  static std::string canonical_key(const std::filesystem::path& path) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(path, ec);
    return ec ? path.string() : canonical.string();
  }

  const std::string& source_name_;
  const std::string& base_dir_;
  FileAccess access_;
  std::vector<std::string> search_dirs_;
  std::map<std::string, std::string> parameters_;
  std::vector<std::string> stack_;
  int includes_ = 0;
  std::size_t included_bytes_ = 0;  // of every file <include> read
  std::size_t elements_ = 0;
  std::size_t substituted_ = 0;  // bytes $name substitution has added, in every file
  std::vector<std::string> included_;  // every file <include> read, in order
};

}  // namespace

MitsubaDocument read_mitsuba_document(const std::string& text, const std::string& source_name,
                                      const std::string& base_dir, const FileAccess& access) {
  DocumentReader reader(source_name, base_dir, access);
  std::error_code ec;
  if (std::filesystem::is_regular_file(source_name, ec)) reader.enter(source_name);
  MitsubaDocument doc;
  doc.root = reader.read(text, source_name, base_dir, 0, doc.major_version);
  doc.included_files = reader.take_included();
  doc.search_dirs = reader.take_search_dirs();
  return doc;
}

std::string mitsuba_lookup(const std::string& name, const std::string& base_dir,
                           const std::vector<std::string>& search_dirs, const std::string& naming_file) {
  namespace fs = std::filesystem;
  const fs::path p(name);
  if (p.is_absolute()) return name;
  const fs::path first = base_dir.empty() ? p : fs::path(base_dir) / p;
  std::error_code ec;
  if (fs::exists(first, ec)) return first.string();
  for (const std::string& dir : search_dirs)
    if (const fs::path candidate = fs::path(dir) / p; fs::exists(candidate, ec)) return candidate.string();
  const fs::path here = fs::path(naming_file).parent_path();
  if (const fs::path beside = here / p; !here.empty() && fs::exists(beside, ec)) return beside.string();
  return first.string();
}

}  // namespace radiant

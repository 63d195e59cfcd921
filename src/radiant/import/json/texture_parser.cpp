// The "textures" section: named checkerboards, images and constants, which material colours
// name instead of giving a value (docs/scene-format.md, "textures").

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "radiant/image/texture_image.h"
#include "radiant/import/json/scene_parsers.h"

namespace radiant {

namespace {

// "scale" (one number or [su, sv]) and "offset" ([ou, ov]): uv' = scale * uv + offset.
UvTransform parse_uv_transform(const JsonNode& node) {
  UvTransform t;
  if (const auto scale = node.find("scale")) {
    if (scale->json().is_number()) {
      t.a = t.e = scale->number({0, 1e6f, true, false});
    } else {
      const std::vector<JsonNode> s = scale->elements(2);
      t.a = s[0].number();
      t.e = s[1].number();
      if (!(t.a != 0 && t.e != 0)) scale->fail("a uv scale must not be 0");
    }
  }
  if (const auto offset = node.find("offset")) {
    const std::vector<JsonNode> o = offset->elements(2);
    t.c = o[0].number();
    t.f = o[1].number();
  }
  return t;
}

// Parses the textures by name, on demand: a "scale" or "mix" names its parts, which may come
// anywhere in the section (JSON objects have no order), so each is parsed when first needed
// and a cycle of names is an error.
class TextureSection {
 public:
  TextureSection(const JsonNode& section, const std::string& base_dir) : section_(section), base_dir_(base_dir) {}

  const Texture& get(const std::string& name, const JsonNode& from) {
    if (const auto done = parsed_.find(name); done != parsed_.end()) return done->second;
    if (!section_.has(name)) from.fail("no texture named '" + name + "' in \"textures\"");
    if (std::find(stack_.begin(), stack_.end(), name) != stack_.end()) from.fail("texture '" + name + "' is made of itself");
    if (stack_.size() >= kMaxTextureLookups) from.fail("textures made of textures more than " + std::to_string(kMaxTextureLookups) + " deep");
    stack_.push_back(name);
    Texture t = parse(section_.at(name));
    stack_.pop_back();
    if (texture_lookups(t, kMaxTextureLookups) > kMaxTextureLookups)
      section_.at(name).fail("texture '" + name + "' is made of more than " + std::to_string(kMaxTextureLookups) + " lookups");
    return parsed_.emplace(name, std::move(t)).first->second;
  }

 private:
  // A part of a scale or mix: a texture's name or a colour (a number is a grey).
  std::shared_ptr<const TextureNode> part(const JsonNode& node, const char* key, Rgb fallback) {
    const auto p = node.find(key);
    if (!p) return texture_node(ConstantTexture{fallback});
    if (p->json().is_string()) return texture_node(get(p->string(), *p));
    return texture_node(ConstantTexture{p->rgb()});
  }

  Texture parse(const JsonNode& node) {
    node.expect_object();
    switch (node.at("type").choice({"checkerboard", "image", "constant", "scale", "mix"})) {
      case 0: {
        node.allow_only({"type", "color0", "color1", "scale", "offset"});
        CheckerTexture c;
        c.color0 = node.rgb_or("color0", c.color0);
        c.color1 = node.rgb_or("color1", c.color1);
        c.to_uv = parse_uv_transform(node);
        return c;
      }
      case 1: return parse_image(node);
      case 2: {
        node.allow_only({"type", "value"});
        return ConstantTexture{node.at("value").rgb()};
      }
      case 3: {
        node.allow_only({"type", "a", "b"});
        return scale_texture(part(node, "a", Rgb(1)), part(node, "b", Rgb(1)));
      }
      default: {
        node.allow_only({"type", "a", "b", "amount"});
        return MixTexture{part(node, "a", Rgb(0)), part(node, "b", Rgb(1)), part(node, "amount", Rgb(0.5f))};
      }
    }
  }

  ImageTexture parse_image(const JsonNode& node) {
    node.allow_only({"type", "file", "raw", "filter", "wrap", "scale", "offset", "multiply"});
    const JsonNode file = node.at("file");
    std::filesystem::path path(file.string());
    if (path.is_relative() && !base_dir_.empty()) path = std::filesystem::path(base_dir_) / path;
    const bool raw = node.boolean_or("raw", false);
    ImageTexture t;
    // Each file is read once, however many textures name it (per decoding).
    const std::string key = path.string() + (raw ? "\n raw" : "\n srgb");
    auto& image = images_[key];
    if (!image) {
      try {
        node.report().read_file(path.string());
        image = std::make_shared<const MipMap>(read_texture_image(path.string(), raw), path.string());
      } catch (const std::exception& e) {
        file.fail(e.what());
      }
    }
    t.image = image;
    if (const auto f = node.find("filter"))
      t.filter = static_cast<TextureFilter>(f->choice({"nearest", "bilinear", "trilinear"}));
    if (const auto w = node.find("wrap")) t.wrap = static_cast<TextureWrap>(w->choice({"repeat", "mirror", "clamp"}));
    t.scale = node.rgb_or("multiply", Rgb(1));
    t.to_uv = parse_uv_transform(node);
    return t;
  }

  const JsonNode& section_;
  const std::string& base_dir_;
  std::map<std::string, Texture> parsed_;
  std::vector<std::string> stack_;
  std::map<std::string, std::shared_ptr<const MipMap>> images_;
};

}  // namespace

TextureIndex parse_textures(const JsonNode& node, const std::string& base_dir, std::vector<Texture>& out) {
  TextureIndex index;
  TextureSection section(node, base_dir);
  for (const auto& [name, t] : node.members()) {
    index[name] = static_cast<std::uint32_t>(out.size());
    out.push_back(section.get(name, t));
  }
  return index;
}

}  // namespace radiant

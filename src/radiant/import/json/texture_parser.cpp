// The "textures" section: named checkerboards, images and constants, which material colours
// name instead of giving a value (docs/scene-format.md, "textures").

#include <filesystem>
#include <map>
#include <memory>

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

Texture parse_texture(const JsonNode& node, const std::string& base_dir,
                      std::map<std::string, std::shared_ptr<const MipMap>>& images) {
  node.expect_object();
  switch (node.at("type").choice({"checkerboard", "image", "constant"})) {
    case 0: {
      node.allow_only({"type", "color0", "color1", "scale", "offset"});
      CheckerTexture c;
      c.color0 = node.rgb_or("color0", c.color0);
      c.color1 = node.rgb_or("color1", c.color1);
      c.to_uv = parse_uv_transform(node);
      return c;
    }
    case 1: {
      node.allow_only({"type", "file", "raw", "filter", "wrap", "scale", "offset", "multiply"});
      const JsonNode file = node.at("file");
      std::filesystem::path path(file.string());
      if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
      const bool raw = node.boolean_or("raw", false);
      ImageTexture t;
      // Each file is read once, however many textures name it (per decoding).
      const std::string key = path.string() + (raw ? "\n raw" : "\n srgb");
      auto& image = images[key];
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
    default: {
      node.allow_only({"type", "value"});
      return ConstantTexture{node.at("value").rgb()};
    }
  }
}

}  // namespace

TextureIndex parse_textures(const JsonNode& node, const std::string& base_dir, std::vector<Texture>& out) {
  TextureIndex index;
  std::map<std::string, std::shared_ptr<const MipMap>> images;
  for (const auto& [name, t] : node.members()) {
    index[name] = static_cast<std::uint32_t>(out.size());
    out.push_back(parse_texture(t, base_dir, images));
  }
  return index;
}

}  // namespace radiant

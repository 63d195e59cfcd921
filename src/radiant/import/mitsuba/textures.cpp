#include "radiant/import/mitsuba/textures.h"

#include <algorithm>
#include <memory>

#include "radiant/image/texture_image.h"
#include "radiant/import/common/excerpt.h"
#include "radiant/import/mitsuba/properties.h"
#include "radiant/import/mitsuba/transform.h"

namespace radiant {

namespace {

// <transform name="to_uv">: the 2D affine part of its matrix.
UvTransform to_uv_of(const MitsubaElement& texture) {
  UvTransform t;
  const MitsubaElement* xf = find_parameter(texture, "to_uv");
  if (!xf) return t;
  if (xf->tag != "transform") xf->fail("to_uv must be a <transform>");
  const Mat4 m = parse_mitsuba_transform(*xf).matrix();
  t.a = m.m[0][0];
  t.b = m.m[0][1];
  t.c = m.m[0][3];
  t.d = m.m[1][0];
  t.e = m.m[1][1];
  t.f = m.m[1][3];
  return t;
}

Texture read_texture(const MitsubaElement& t, MitsubaContext& ctx) {
  t.used = true;
  if (t.type() == "checkerboard") {
    CheckerTexture c;  // Mitsuba's defaults: 0.4 and 0.2
    c.color0 = color_parameter(t, "color0", Rgb(0.4f), ColorKind::kReflectance, ctx.report);
    c.color1 = color_parameter(t, "color1", Rgb(0.2f), ColorKind::kReflectance, ctx.report);
    c.to_uv = to_uv_of(t);
    note_unused(t, ctx.report);
    return c;
  }
  ImageTexture image;
  const MitsubaElement* file = find_parameter(t, "filename");
  if (!file) t.fail("missing parameter \"filename\"");
  const std::string path = ctx.resolve_path(string_parameter(t, "filename", ""), *file);
  const bool raw = boolean_parameter(t, "raw", false);
  auto& decoded = ctx.images[path + (raw ? "\n raw" : "\n srgb")];
  if (!decoded) {
    try {
      ctx.report.read_file(path);
      decoded = std::make_shared<const MipMap>(read_texture_image(path, raw), path);
    } catch (const std::exception& e) {
      file->fail(e.what());
    }
  }
  image.image = decoded;
  // Mitsuba filters bitmaps bilinearly, without MIP levels.
  const std::string filter = string_parameter(t, "filter_type", "bilinear");
  if (filter == "nearest") image.filter = TextureFilter::kNearest;
  else if (filter == "bilinear") image.filter = TextureFilter::kBilinear;
  else find_parameter(t, "filter_type")->fail("filter_type must be nearest or bilinear");
  const std::string wrap = string_parameter(t, "wrap_mode", "repeat");
  if (wrap == "repeat") image.wrap = TextureWrap::kRepeat;
  else if (wrap == "mirror") image.wrap = TextureWrap::kMirror;
  else if (wrap == "clamp") image.wrap = TextureWrap::kClamp;
  else find_parameter(t, "wrap_mode")->fail("wrap_mode must be repeat, mirror or clamp");
  // Mitsuba looks bitmaps up with v running down the image (uv (0, 0) is the first texel's
  // corner), Radiant with v running up: v is turned over after to_uv.
  UvTransform m = to_uv_of(t);
  m = {m.a, m.b, m.c, -m.d, -m.e, 1 - m.f};
  image.to_uv = m;
  note_unused(t, ctx.report);
  return image;
}

}  // namespace

namespace {

bool uses_mesh_attribute_within(const MitsubaElement& object, std::string_view name, const MitsubaContext& ctx, int depth) {
  if (depth > 32) return false;  // deeper than any scene; references that loop end here
  if (object.tag == "texture" && object.type() == "mesh_attribute") {
    const MitsubaElement* n = find_parameter(object, "name");
    return n && n->attribute_or("value", "") == name;
  }
  for (const MitsubaElement& c : object.children) {
    const MitsubaElement* target = &c;
    if (c.tag == "ref") {
      const auto found = ctx.ids.find(c.attribute_or("id", ""));
      if (found == ctx.ids.end()) continue;  // reported where the reference is read
      target = found->second;
    }
    if ((target->tag == "bsdf" || target->tag == "texture") && uses_mesh_attribute_within(*target, name, ctx, depth + 1))
      return true;
  }
  return false;
}

}  // namespace

bool uses_mesh_attribute(const MitsubaElement& object, std::string_view name, const MitsubaContext& ctx) {
  return uses_mesh_attribute_within(object, name, ctx, 0);
}

const MitsubaElement* texture_element(const MitsubaElement& p, MitsubaContext& ctx) {
  const MitsubaElement* texture = &p;
  if (p.tag == "ref") {
    const auto found = ctx.ids.find(p.attribute("id"));
    if (found == ctx.ids.end()) p.fail("no element with id \"" + excerpt(p.attribute("id")) + "\"");
    texture = found->second;
  }
  return texture->tag == "texture" ? texture : nullptr;
}

int texture_index(const MitsubaElement& texture, MitsubaContext& ctx) {
  if (texture.type() != "checkerboard" && texture.type() != "bitmap") return -1;
  if (const auto known = ctx.textures.find(&texture); known != ctx.textures.end()) return known->second;
  const int index = static_cast<int>(ctx.scene.textures.size());
  ctx.scene.textures.push_back(read_texture(texture, ctx));
  ctx.textures.emplace(&texture, index);
  return index;
}

int texture_slot(const MitsubaElement& parent, std::string_view name, MitsubaContext& ctx) {
  const MitsubaElement* p = find_parameter(parent, name);
  if (!p) return -1;
  if (p->tag == "texture" || p->tag == "ref") {
    p->used = true;
    const MitsubaElement* texture = texture_element(*p, ctx);
    if (!texture) p->fail("expected a <texture>");
    texture->used = true;
    const int index = texture_index(*texture, ctx);
    if (index < 0) ctx.report.count("texture '" + texture->type() + "'");
    return index;
  }
  ctx.scene.textures.push_back(ConstantTexture{color_parameter(parent, name, Rgb(1), ColorKind::kUnbounded, ctx.report)});
  return static_cast<int>(ctx.scene.textures.size() - 1);
}

Rgb colour_or_texture(const MitsubaElement& bsdf, std::string_view name, Rgb fallback, MitsubaContext& ctx, Material& m) {
  const MitsubaElement* p = find_parameter(bsdf, name);
  if (!p || (p->tag != "texture" && p->tag != "ref")) return color_parameter(bsdf, name, fallback, ColorKind::kReflectance, ctx.report);
  const MitsubaElement* texture = texture_element(*p, ctx);
  const std::string attribute = texture && texture->type() == "mesh_attribute" ? string_parameter(*texture, "name", "") : "";
  if (attribute == "vertex_color" || attribute == "face_color") {
    // The mesh's vertex colours (Mitsuba reads a PLY's as "vertex_color"), or its face colours,
    // which the mesh carries as vertex colours (the shape asked for them, uses_mesh_attribute);
    // the fallback stands in where one colour is needed.
    p->used = texture->used = true;
    m.maps.vertex_colors = true;
    note_unused(*texture, ctx.report);
    return fallback;
  }
  const int index = texture ? texture_index(*texture, ctx) : -1;
  if (index < 0) return color_parameter(bsdf, name, fallback, ColorKind::kReflectance, ctx.report);  // counts it
  p->used = true;
  texture->used = true;
  m.maps.reflectance = index;
  const Rgb mean = texture_mean(ctx.scene.textures[std::size_t(index)]);
  return {std::clamp(mean.r, 0.0f, 1.0f), std::clamp(mean.g, 0.0f, 1.0f), std::clamp(mean.b, 0.0f, 1.0f)};
}

}  // namespace radiant

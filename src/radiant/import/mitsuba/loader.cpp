// Mitsuba 3 XML import: reads the document (xml.h), then turns its top-level objects into
// a Scene: the sensor first (its handedness decides whether the world is mirrored), then the
// integrator, shapes and emitters. Objects with an id may be referenced from anywhere, before
// or after their definition. Everything the importer cannot express is listed in one warning.

#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/common/excerpt.h"

#include <filesystem>
#include <set>

#include "radiant/import/common/scene_text.h"
#include "radiant/import/mitsuba/context.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// Every object with an id, at any depth (Mitsuba lets nested objects be referenced too).
void collect_ids(const MitsubaElement& e, std::map<std::string, const MitsubaElement*>& ids) {
  for (const MitsubaElement& c : e.children) {
    if (c.tag != "ref") {
      if (const std::string* id = c.find_attribute("id")) {
        if (const auto [it, inserted] = ids.emplace(*id, &c); !inserted)
          c.fail("id \"" + *id + "\" is already used at " + it->second->where());
      }
    }
    collect_ids(c, ids);
  }
}

// <alias id="a" as="b"/>: b names the same object as a.
void apply_aliases(const MitsubaElement& root, std::map<std::string, const MitsubaElement*>& ids) {
  for (const MitsubaElement& c : root.children) {
    if (c.tag != "alias") continue;
    c.used = true;
    const auto it = ids.find(c.attribute("id"));
    if (it == ids.end()) c.fail("no object has id \"" + c.attribute("id") + "\"");
    if (!ids.emplace(c.attribute("as"), it->second).second) c.fail("id \"" + c.attribute("as") + "\" is already used");
  }
}

// The ids that <ref> elements name, so that a referenced top-level area emitter is not
// reported as detached.
void collect_references(const MitsubaElement& e, std::set<std::string>& out) {
  for (const MitsubaElement& c : e.children) {
    if (c.tag == "ref") out.insert(c.attribute_or("id", ""));
    collect_references(c, out);
  }
}

// With no sensor, Mitsuba's default: at the origin looking along +z, 768 x 576, 4 spp.
void default_sensor(MitsubaContext& ctx) {
  ctx.scene.settings.width = 768;
  ctx.scene.settings.height = 576;
  ctx.scene.camera = Camera{};
  ctx.scene.camera.position = {0, 0, 0};
  ctx.scene.camera.look_at = {0, 0, 1};
  ctx.report.count("no sensor (a camera at the origin looking along +z stands in)");
}

Scene build(const MitsubaDocument& doc, const std::string& source_name, const std::string& base_dir,
            ImportReport* report) {
  MitsubaContext ctx;
  if (report) ctx.report.set_access(report->access());
  ctx.source = source_name;
  ctx.base_dir = base_dir;
  ctx.search_dirs = doc.search_dirs;
  ctx.scene.source = source_name;
  const MitsubaElement& root = doc.root;
  collect_ids(root, ctx.ids);
  apply_aliases(root, ctx.ids);
  std::set<std::string> referenced;
  collect_references(root, referenced);

  bool have_sensor = false;
  for (const MitsubaElement& c : root.children) {
    if (c.tag != "sensor") continue;
    if (have_sensor) {
      ctx.report.count("a second sensor (the first is used)");
      c.used = true;
      continue;
    }
    apply_mitsuba_sensor(c, ctx);
    have_sensor = true;
  }
  if (!have_sensor) default_sensor(ctx);

  for (const MitsubaElement& c : root.children) {
    if (c.tag == "sensor" || c.tag == "alias") continue;
    if (c.tag == "integrator") {
      apply_mitsuba_integrator(c, ctx);
    } else if (c.tag == "shape") {
      add_mitsuba_shape(c, ctx);
    } else if (c.tag == "emitter") {
      if (c.type() == "area" && referenced.count(c.attribute_or("id", "")) > 0) {
        c.used = true;  // lit through the shapes that reference it
        continue;
      }
      add_mitsuba_emitter(c, ctx);
    } else if (c.find_attribute("id") && (c.tag == "bsdf" || c.tag == "texture" || c.tag == "spectrum")) {
      c.used = true;  // used where it is referenced
    } else {
      ctx.report.count("top-level <" + excerpt(c.tag) + (c.type().empty() ? "" : " type='" + excerpt(c.type()) + "'") + "> (ignored)");
    }
  }
  if (ctx.scene.meshes.empty()) ctx.report.count("no shapes Radiant can draw");
  fit_lights_to_scene(ctx.scene.lights, bounds_of(ctx.scene.meshes));
  ctx.report.summarize(source_name, "Mitsuba features not supported (ignored or approximated)");
  if (report) report->append(ctx.report);
  return std::move(ctx.scene);
}

}  // namespace

Scene load_mitsuba_text(const std::string& text, const std::string& source_name, const std::string& base_dir,
                        ImportReport* report) {
  const MitsubaDocument doc = read_mitsuba_document(text, source_name, base_dir, report ? report->access() : FileAccess{});
  if (report)
    for (const std::string& included : doc.included_files) report->read_file(included);
  return build(doc, source_name, base_dir, report);
}

Scene load_mitsuba_file(const std::string& path, ImportReport* report) {
  return load_mitsuba_text(read_scene_text(path), path, std::filesystem::path(path).parent_path().string(), report);
}

}  // namespace radiant

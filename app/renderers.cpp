#include "renderers.h"

#include <stdexcept>

namespace radiant::app {

namespace {
constexpr RendererEntry kRenderers[] = {
    {"raster", render_raster, raster_memory},          {"whitted", render_trace, trace_memory},
    {"direct", render_trace, trace_memory},            {"path", render_trace, trace_memory},
    {"radiosity", render_radiosity, radiosity_memory},
};
}  // namespace

std::span<const RendererEntry> renderers() { return kRenderers; }

const RendererEntry& find_renderer(const std::string& name) {
  std::string names;
  for (const RendererEntry& r : kRenderers) {
    if (name == r.name) return r;
    names += std::string(names.empty() ? "" : ", ") + r.name;
  }
  throw std::invalid_argument("--renderer: '" + name + "' is not one of " + names);
}

}  // namespace radiant::app

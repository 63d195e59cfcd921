#pragma once
// Named materials of the lecture's list (mirror, styrofoam, construction paper, plastic, gold)
// and a few more, each one of the library's models with fixed parameters. See
// docs/materials.md for what each stands for.

#include <optional>
#include <span>
#include <string_view>

#include "radiant/material/material.h"

namespace radiant {

std::span<const std::string_view> material_preset_names();
std::optional<Bsdf> material_preset(std::string_view name);

}  // namespace radiant

#pragma once
// Validators the CLI11 ones lack, and the rule that an option the chosen renderer would not
// use is said, never silently dropped.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "render_args.h"

namespace radiant::app {

// A finite number ("nan" and "inf" pass CLI11's Range checks, whose comparisons they fail).
const CLI::Validator& finite_number();
// A whole number that fits in 64 bits unsigned (CLI11 2.1 saturates larger ones silently).
const CLI::Validator& uint64_number();

// For `radiant render`: throws std::invalid_argument for a file option (--checkpoint, ...)
// the renderer would not use, and prints a warning for any other such option; `given(name)`
// says whether the command line named the option.
void check_renderer_options(const std::string& renderer, const std::function<bool(const std::string&)>& given);

// For `radiant render`: a warning for each option that does nothing with the value of another
// (--checkpoint-interval without --checkpoint, --shadow-map-res with --shadows off, ...).
void check_option_pairs(const RenderArgs& args, const std::function<bool(const std::string&)>& given);

// For `radiant render --renderer radiosity`: a warning for each option that does nothing with
// this display mode, or (`loading`) with a solution loaded rather than solved.
void check_radiosity_options(const std::string& display, const std::string& solver, bool loading,
                             const std::function<bool(const std::string&)>& given);

}  // namespace radiant::app

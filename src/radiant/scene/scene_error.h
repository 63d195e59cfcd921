#pragma once
// The one error type of scene loading. Its message is a single line that names the file and
// the place in it ("scenes/x.json: /materials/red/albedo: value 1.2 is above 1").

#include <stdexcept>
#include <string>

#include "radiant/util/short_message.h"

namespace radiant {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& place, const std::string& what)
      : std::runtime_error(short_message(file + (place.empty() ? "" : ": " + place) + ": " + what)) {}
};

}  // namespace radiant

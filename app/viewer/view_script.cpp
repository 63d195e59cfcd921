#include "viewer/view_script.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace radiant::app {

std::vector<ViewAction> read_view_script(const std::string& path) {
  // Each verb and how many words follow it.
  static const std::map<std::string, int> kVerbs = {
      {"renderer", 1}, {"shading", 1}, {"shadows", 1}, {"spp", 1},  {"exposure", 1}, {"tonemap", 1}, {"orbit", 2},
      {"dolly", 1},    {"pan", 2},     {"albedo", 4},  {"wait", 0}, {"save", 1},     {"screenshot", 1}, {"quit", 0},
      {"split", 1},    {"wipe", 1},    {"show", 1},    {"reference", 0}, {"sleep", 1}};
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the script");
  std::vector<ViewAction> actions;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::istringstream words(text);
    ViewAction a;
    a.line = line;
    if (!(words >> a.verb) || a.verb[0] == '#') continue;
    for (std::string w; words >> w;) a.words.push_back(w);
    const auto verb = kVerbs.find(a.verb);
    if (verb == kVerbs.end()) throw std::invalid_argument(path + ":" + std::to_string(line) + ": unknown action '" + a.verb + "'");
    if (int(a.words.size()) != verb->second)
      throw std::invalid_argument(path + ":" + std::to_string(line) + ": " + a.verb + " takes " + std::to_string(verb->second) +
                                  " word(s), got " + std::to_string(a.words.size()));
    actions.push_back(std::move(a));
  }
  return actions;
}

}  // namespace radiant::app

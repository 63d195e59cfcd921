#pragma once
// Checking, before any work, the files a command will write: each one's folder exists and
// is writable, and none is one of the command's inputs or another of its outputs (compared as
// files, by device and inode, not by spelling: `./a.png` and `a.png` are one file). So a long
// render never ends by failing to write, or by writing over its own scene.

#include <string>
#include <vector>

namespace radiant::app {

struct NamedPath {
  std::string path;
  std::string option;  // how the command line named it: "-o", "--checkpoint", "the scene"
};

// Throws std::invalid_argument naming the path and the option on the first problem.
void check_output_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

// Whether a and b are the same file: by device and inode when both exist, else by their
// absolute, normalised paths (through any links that exist).
bool same_file(const std::string& a, const std::string& b);

}  // namespace radiant::app

#pragma once

#include <string>
#include <vector>

namespace slamsim::sim {

// Finds the project's robots/, worlds/ and scenarios/ folders. The root is $SLAMSIM_ROOT when
// set, else the source tree the binary was built from.
class ResourceLocator {
 public:
  ResourceLocator();
  explicit ResourceLocator(std::string root) : root_(std::move(root)) {}

  const std::string& root() const { return root_; }
  std::string worldXml(const std::string& world) const;   // worlds/<name>/world.xml
  std::string worldDir(const std::string& world) const;   // worlds/<name>
  std::string robotYaml(const std::string& robot) const;  // robots/<name>/robot.yaml

  // Sorted names of what exists, for `slamsim list` and for "did you mean" messages.
  std::vector<std::string> worlds() const;
  std::vector<std::string> robots() const;
  std::vector<std::string> scenarios() const;  // paths relative to the root

  // The scenario file `run` opens for what the user typed: an existing path as it is, else a
  // shipped scenario by name (`living_room_loop`) or by its path under the root
  // (`scenarios/living_room_loop.yaml`), so `slamsim list`'s names work from any directory.
  // Unresolvable input comes back unchanged (the loader then reports it).
  std::string scenarioPath(const std::string& typed) const;

 private:
  std::string root_;
};

bool fileExists(const std::string& path);

}  // namespace slamsim::sim

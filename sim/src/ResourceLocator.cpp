#include "sim/ResourceLocator.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#ifndef SLAMSIM_RESOURCE_ROOT
#define SLAMSIM_RESOURCE_ROOT "."
#endif

namespace slamsim::sim {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> subdirectoriesWith(const fs::path& dir, const std::string& file) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / file)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

ResourceLocator::ResourceLocator() {
  const char* env = std::getenv("SLAMSIM_ROOT");
  root_ = (env != nullptr && env[0] != '\0') ? env : SLAMSIM_RESOURCE_ROOT;
}

std::string ResourceLocator::worldDir(const std::string& world) const {
  return root_ + "/worlds/" + world;
}

std::string ResourceLocator::worldXml(const std::string& world) const {
  return worldDir(world) + "/world.xml";
}

std::string ResourceLocator::robotYaml(const std::string& robot) const {
  return root_ + "/robots/" + robot + "/robot.yaml";
}

std::vector<std::string> ResourceLocator::worlds() const {
  return subdirectoriesWith(fs::path(root_) / "worlds", "world.xml");
}

std::vector<std::string> ResourceLocator::robots() const {
  return subdirectoriesWith(fs::path(root_) / "robots", "robot.yaml");
}

std::vector<std::string> ResourceLocator::scenarios() const {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(root_) / "scenarios", ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      paths.push_back("scenarios/" + entry.path().filename().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::string ResourceLocator::scenarioPath(const std::string& typed) const {
  if (fileExists(typed)) return typed;
  for (const fs::path& candidate : {fs::path(root_) / typed, fs::path(root_) / "scenarios" / typed,
                                    fs::path(root_) / "scenarios" / (typed + ".yaml")}) {
    if (fileExists(candidate.string())) return candidate.string();
  }
  return typed;
}

}  // namespace slamsim::sim

#pragma once

#include <string>

// Paths the tests use, fixed at configure time.
namespace slamsim::test {

inline std::string sourceDir() { return SLAMSIM_TEST_SOURCE_DIR; }
inline std::string binaryDir() { return SLAMSIM_TEST_BINARY_DIR; }
inline std::string robotYaml() { return sourceDir() + "/robots/mecanum/robot.yaml"; }
inline std::string flatWorldXml() { return sourceDir() + "/tests/data/worlds/flat/world.xml"; }
inline std::string worldXml(const std::string& name) {
  return sourceDir() + "/worlds/" + name + "/world.xml";
}
inline std::string testWorldDir(const std::string& name) {
  return sourceDir() + "/tests/data/worlds/" + name;
}
inline std::string slamsimBinary() { return binaryDir() + "/bin/slamsim"; }

}  // namespace slamsim::test

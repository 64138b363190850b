// libFuzzer target: any bytes as a scenario file must end in a validated configuration or a
// ConfigError naming where, or an IoError / SimError naming the resource file it read (never
// another exception, never a crash).
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/ConfigNode.h"
#include "harness/scenario/ScenarioConfig.h"
#include "sim/MujocoModel.h"
#include "sim/ResourceLocator.h"
#include "slam_core/io/AtomicFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const slamsim::sim::ResourceLocator resources;
  try {
    const slamsim::config::ConfigNode root = slamsim::config::ConfigNode::loadString(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    slamsim::harness::loadScenario(root, "fuzz.yaml", resources);
  } catch (const slamsim::config::ConfigError&) {
  } catch (const slamsim::core::IoError&) {
  } catch (const slamsim::sim::SimError&) {
  }
  return 0;
}

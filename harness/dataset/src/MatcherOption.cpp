#include "harness/dataset/MatcherOption.h"

#include "config/ConfigNode.h"

namespace slamsim::harness {
namespace {

void findMatcherKeys(const nlohmann::ordered_json& node, const std::string& prefix,
                     std::vector<std::string>& keys) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      findMatcherKeys(*it, key, keys);
    } else if (it.key() == "matcher" && it->is_string()) {
      keys.push_back(key);
    }
  }
}

// The dotted paths of the settings named `matcher` in the pipeline's defaults.
std::vector<std::string> matcherKeys(const core::PipelineEntry& entry) {
  const config::ConfigNode none = config::ConfigNode::loadString("{}", "defaults");
  std::vector<std::string> keys;
  findMatcherKeys(entry.read(none)->echo(), "", keys);
  return keys;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string matcherOverride(const core::PipelineEntry& entry, const std::string& matcher) {
  const std::vector<std::string> keys = matcherKeys(entry);
  if (keys.size() == 1) return keys.front() + "=" + matcher;
  const std::string option = "--matcher " + matcher + ": pipeline " + entry.name;
  if (keys.empty()) {
    throw config::ConfigError(option + " has no scan-matcher setting (pipelines with one: " +
                              joined(pipelinesWithMatcher()) + ")");
  }
  // Several matchers (a front end's and a loop closure's, say): which one is meant is the
  // user's to say.
  throw config::ConfigError(option + " has several scan-matcher settings (" + joined(keys) +
                            "); pick one with --set KEY=" + matcher);
}

std::vector<std::string> pipelinesWithMatcher() {
  std::vector<std::string> names;
  for (const core::PipelineEntry& entry : core::PipelineRegistry::instance().entries()) {
    if (matcherKeys(entry).size() == 1) names.push_back(entry.name);
  }
  return names;
}

}  // namespace slamsim::harness

#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/ConfigFields.h"
#include "config/NamedRegistry.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::core {

// A pipeline's settings as read from a scenario's `slam:` section (or `slamsim dataset --set`).
class PipelineSettings {
 public:
  virtual ~PipelineSettings() = default;
  // The settings' keys and values, for run.json; reading this back gives the same settings.
  virtual nlohmann::ordered_json echo() const = 0;
};

// One registered pipeline: its name, the messages it takes in (those it cannot work without and
// those it also uses), its settings reader and its factory. `create` receives the settings `read`
// returned, the map frame's origin and the run's seed (a pipeline that draws random numbers seeds
// them from it).
struct PipelineEntry {
  std::string name;
  std::string description;
  PipelineInputs inputs;
  std::function<std::shared_ptr<const PipelineSettings>(const config::ConfigNode& slam)> read;
  std::function<std::unique_ptr<SlamPipeline>(const PipelineSettings& settings, const Pose2& origin,
                                              std::uint64_t seed)>
      create;
};

// Every pipeline by name, in registration order. The list is in PipelineRegistry.cpp: one
// line per pipeline.
class PipelineRegistry : public config::NamedRegistry<PipelineEntry> {
 public:
  PipelineRegistry() : NamedRegistry("pipeline") {}
  static const PipelineRegistry& instance();
};

// The settings type behind an entry whose Settings struct lists its keys in fields().
template <class Settings>
class FieldSettings : public PipelineSettings {
 public:
  explicit FieldSettings(Settings value) : value(std::move(value)) {}
  nlohmann::ordered_json echo() const override { return config::echoFields(value); }
  Settings value;
};

template <class Settings, class = void>
struct HasValidate : std::false_type {};
template <class Settings>
struct HasValidate<Settings, std::void_t<decltype(std::declval<const Settings&>().validate(
                                 std::declval<const config::ConfigNode&>()))>> : std::true_type {};

// An entry for a pipeline configured by `Settings` (a struct with fields()) and built by
// `factory(const Settings&, const Pose2& origin, std::uint64_t seed)`.
template <class Settings, class Factory>
PipelineEntry makePipelineEntry(std::string name, std::string description, PipelineInputs inputs,
                                Factory factory) {
  PipelineEntry entry;
  entry.name = std::move(name);
  entry.description = std::move(description);
  entry.inputs = inputs;
  entry.read = [](const config::ConfigNode& slam) -> std::shared_ptr<const PipelineSettings> {
    Settings settings;
    config::readFields(slam, settings);
    // Checks across keys, for settings that have them (`void validate(const ConfigNode&)`).
    if constexpr (HasValidate<Settings>::value) settings.validate(slam);
    return std::make_shared<FieldSettings<Settings>>(settings);
  };
  entry.create = [factory](const PipelineSettings& settings, const Pose2& origin,
                           std::uint64_t seed) -> std::unique_ptr<SlamPipeline> {
    return factory(static_cast<const FieldSettings<Settings>&>(settings).value, origin, seed);
  };
  return entry;
}

}  // namespace slamsim::core

#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/ConfigNode.h"

namespace slamsim::config {

// Entries (each with a `name` member) kept in registration order, found by name; what the
// pipeline and the sensor registries share. `kind` names what is registered in the error for
// an unknown name ("pipeline", "sensor").
template <class Entry>
class NamedRegistry {
 public:
  explicit NamedRegistry(std::string kind) : kind_(std::move(kind)) {}

  void add(Entry entry) { entries_.push_back(std::move(entry)); }

  bool has(const std::string& name) const { return lookup(name) != nullptr; }

  // The entry for `name`; ConfigError listing the known names when there is none.
  const Entry& find(const std::string& name) const {
    if (const Entry* e = lookup(name)) return *e;
    std::string known;
    for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
    throw ConfigError("unknown " + kind_ + " '" + name + "' (known: " + known + ")");
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  const Entry* lookup(const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace slamsim::config

#pragma once

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "config/ConfigNode.h"

namespace slamsim::config {

// One definition per settings key. A settings struct lists its keys once, in
//
//   template <class Fields> void fields(Fields& f) {
//     f("key_distance", key_distance, Range::positive());
//     f.choice("matcher", matcher, {{"icp", Matcher::kIcp}, {"correlative", ...}});
//     f.section("icp", icp);  // a nested struct with its own fields()
//     f.group("noise", [&](auto& noise) {  // a nested section of this struct's own members
//       noise("dropout", dropout, Range::closed(0, 1));
//     });
//   }
//
// and both the reader (YAML -> struct, validated) and the echo (struct -> JSON, for run.json)
// walk that list, so a key can never be read under one name and echoed under another, and
// read(echo(read(x))) == read(x).

// Reads each field from a node, keeping the struct's value as the default.
class FieldReader {
 public:
  explicit FieldReader(const ConfigNode& node) : node_(node) {}

  void operator()(const char* key, double& value, Range range = Range::any()) {
    value = node_.getDouble(key, value, range);
  }
  void operator()(const char* key, int& value, Range range = Range::any()) {
    value = static_cast<int>(node_.getInt(key, value, range));
  }
  void operator()(const char* key, size_t& value, Range range = Range::nonNegative()) {
    value = static_cast<size_t>(node_.getInt(key, static_cast<long long>(value), range));
  }
  void operator()(const char* key, bool& value) { value = node_.getBool(key, value); }
  void operator()(const char* key, std::string& value) { value = node_.getString(key, value); }
  void operator()(const char* key, std::string& value, const std::vector<std::string>& allowed) {
    value = node_.getString(key, value, allowed);
  }
  // A non-empty list of [x, y] points (a path's waypoints).
  void operator()(const char* key, std::vector<std::array<double, 2>>& value) {
    if (node_.has(key)) value = node_.requirePoints(key);
  }
  // A fixed-length list of numbers, each in `range` (a box's size).
  template <size_t N>
  void operator()(const char* key, std::array<double, N>& value, Range range = Range::any()) {
    const std::vector<double> read =
        node_.getNumbers(key, std::vector<double>(value.begin(), value.end()), N, range);
    std::copy(read.begin(), read.end(), value.begin());
  }
  // A key echoed only when its value is not `unset` (FieldEcho), so configurations written
  // before the key existed keep their echo, and the hash sweeps name their runs by.
  template <class T, class... Validation>
  void echoedWhenSet(const char* key, T& value, const T& unset, const Validation&... validation) {
    (void)unset;
    (*this)(key, value, validation...);
  }
  template <class Enum>
  void choice(const char* key, Enum& value,
              const std::vector<std::pair<std::string, Enum>>& options) {
    std::vector<std::string> names;
    std::string current;
    for (const auto& [name, v] : options) {
      names.push_back(name);
      if (v == value) current = name;
    }
    const std::string chosen = node_.getString(key, current, names);
    for (const auto& [name, v] : options) {
      if (name == chosen) value = v;
    }
  }
  template <class Settings>
  void section(const char* key, Settings& settings) {
    const ConfigNode child = node_.child(key);
    FieldReader reader(child);
    settings.fields(reader);
    child.done();
  }
  template <class ListFields>
  void group(const char* key, ListFields list) {
    const ConfigNode child = node_.child(key);
    FieldReader reader(child);
    list(reader);
    child.done();
  }

 private:
  const ConfigNode& node_;
};

// Writes each field into a JSON object, in the order fields() lists them.
class FieldEcho {
 public:
  explicit FieldEcho(nlohmann::ordered_json& out) : out_(out) {}

  // The extra arguments (a range, the allowed strings) only matter to the reader.
  template <class T, class... Validation>
  void operator()(const char* key, const T& value, const Validation&...) {
    out_[key] = value;
  }
  template <class T, class... Validation>
  void echoedWhenSet(const char* key, const T& value, const T& unset, const Validation&...) {
    if (!(value == unset)) out_[key] = value;
  }
  template <class Enum>
  void choice(const char* key, const Enum& value,
              const std::vector<std::pair<std::string, Enum>>& options) {
    for (const auto& [name, v] : options) {
      if (v == value) out_[key] = name;
    }
  }
  template <class Settings>
  void section(const char* key, const Settings& settings) {
    nlohmann::ordered_json child = nlohmann::ordered_json::object();
    FieldEcho echo(child);
    Settings copy = settings;  // fields() takes its members by reference, for the reader
    copy.fields(echo);
    out_[key] = child;
  }
  template <class ListFields>
  void group(const char* key, ListFields list) {
    nlohmann::ordered_json child = nlohmann::ordered_json::object();
    FieldEcho echo(child);
    list(echo);
    out_[key] = child;
  }

 private:
  nlohmann::ordered_json& out_;
};

// Reads `settings` from `node`. The caller calls node.done() once every reader of that node
// has run, so a key nobody defines is rejected with its file, line and path.
template <class Settings>
void readFields(const ConfigNode& node, Settings& settings) {
  FieldReader reader(node);
  settings.fields(reader);
}

template <class Settings>
nlohmann::ordered_json echoFields(const Settings& settings) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  FieldEcho echo(out);
  Settings copy = settings;
  copy.fields(echo);
  return out;
}

}  // namespace slamsim::config

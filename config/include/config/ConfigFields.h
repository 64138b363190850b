#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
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
//     f.required("waypoint", waypoint);         // no default: the key must be given
//     f.optional("fixed_yaw", fixed_yaw);       // a std::optional, echoed only when set
//     f.sections("checkpoints", checkpoints);   // a list of structs with their own fields()
//     f.rows("waypoints", waypoints, "[x, y]",  // a non-empty list of rows of numbers
//            [](const Point& p) { return std::array<double, 2>{p.x, p.y}; },
//            [](const std::array<double, 2>& r) { return Point{r[0], r[1]}; });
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
  // An int's range never reaches past what an int holds, so a huge value is refused with the
  // key's range rather than wrapping around into it.
  void operator()(const char* key, int& value, Range range = Range::any()) {
    range.lo = std::max(range.lo, static_cast<double>(std::numeric_limits<int>::min()));
    range.hi = std::min(range.hi, static_cast<double>(std::numeric_limits<int>::max()));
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
  template <class T, class... Validation>
  void required(const char* key, T& value, const Validation&... validation) {
    if (!node_.has(key)) node_.fail(key, "missing required key");
    (*this)(key, value, validation...);
  }
  // Absent stays unset: a key whose absence means something other than any value.
  template <class T, class... Validation>
  void optional(const char* key, std::optional<T>& value, const Validation&... validation) {
    if (!node_.has(key)) return;
    T v{};
    (*this)(key, v, validation...);
    value = v;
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
  // May be absent (no items); when given, a non-empty list of sections, each read like section().
  template <class Settings>
  void sections(const char* key, std::vector<Settings>& items) {
    if (!node_.has(key)) return;
    items.clear();
    for (const ConfigNode& child : node_.requireSectionList(key)) {
      Settings item;
      FieldReader reader(child);
      item.fields(reader);
      child.done();
      items.push_back(std::move(item));
    }
  }
  // A required, non-empty list of rows of finite numbers, each made an item by `fromRow`. The
  // row is the std::array `toRow` returns (the echo's half), whose size is the row's width;
  // `form` names its columns in messages ("[t, vx, vy, wz]").
  template <class Item, class ToRow, class FromRow>
  void rows(const char* key, std::vector<Item>& items, const char* form, ToRow, FromRow fromRow) {
    using Row = std::invoke_result_t<ToRow, const Item&>;
    items.clear();
    for (const std::vector<double>& numbers :
         node_.requireRows(key, form, std::tuple_size_v<Row>)) {
      Row row;
      std::copy(numbers.begin(), numbers.end(), row.begin());
      items.push_back(fromRow(row));
    }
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
  template <class T, class... Validation>
  void required(const char* key, const T& value, const Validation&...) {
    out_[key] = value;
  }
  template <class T, class... Validation>
  void optional(const char* key, const std::optional<T>& value, const Validation&...) {
    if (value) out_[key] = *value;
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
  // Only when there are items, as the reader takes an absent key for none.
  template <class Settings>
  void sections(const char* key, const std::vector<Settings>& items) {
    if (items.empty()) return;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (Settings item : items) {  // a copy: fields() takes its members by reference
      nlohmann::ordered_json child = nlohmann::ordered_json::object();
      FieldEcho echo(child);
      item.fields(echo);
      list.push_back(child);
    }
    out_[key] = list;
  }
  template <class Item, class ToRow, class FromRow>
  void rows(const char* key, const std::vector<Item>& items, const char*, ToRow toRow, FromRow) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Item& item : items) list.push_back(toRow(item));
    out_[key] = list;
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

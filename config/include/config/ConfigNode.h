#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamsim::config {

// A configuration problem, already phrased for the user as "<where>: <key>: <what>", where
// <where> is "file:line:column" or the `--set` override that supplied the value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number as messages show it (six significant digits, no trailing zeros).
std::string formatNumber(double v);

// Accepted interval of a number. Open ends say "must be > lo" rather than ">= lo".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Range closed(double lo, double hi) { return {lo, hi}; }
  bool contains(double v) const;
  std::string describe() const;
};

// Where a configuration tree came from, shared by every node of it.
struct ConfigSource {
  std::string file;
  std::map<std::string, std::string> overrides;  // dotted key path -> "--set path=value"
};

// A value handed on as YAML text rather than read here (a study's `--set` values): a scalar as
// written, a section or list in flow style, with the place it stands in the file.
struct ConfigValue {
  std::string text;
  bool scalar = false;
  bool list = false;
  std::string where;  // "file:line:column"
  std::string path;   // dotted key path, list items as key[i]

  [[noreturn]] void fail(const std::string& problem) const;
};

// A YAML mapping that is read key by key with validation. Every getter records the key as
// known; done() then rejects any key nobody asked for. All errors are ConfigError with the
// file, line, column and dotted key path of the offending entry.
class ConfigNode {
 public:
  // Parses a YAML file (duplicate keys are errors) and applies `--set a.b=value` overrides.
  static ConfigNode loadFile(const std::string& path, const std::vector<std::string>& overrides);
  // Parses YAML text as if it came from `source_name` (tests, embedded defaults).
  static ConfigNode loadString(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& overrides = {});

  bool has(const std::string& key) const;
  // A nested mapping; when absent, an empty one (all its keys take their defaults).
  ConfigNode child(const std::string& key) const;
  ConfigNode requireChild(const std::string& key) const;
  // A non-empty list of mappings, each read and checked like a child section.
  std::vector<ConfigNode> requireSectionList(const std::string& key) const;
  // Keys of this mapping in file order (for sections whose keys are names, like sensors).
  std::vector<std::string> keys() const;

  double getDouble(const std::string& key, double fallback, Range range = Range::any()) const;
  double requireDouble(const std::string& key, Range range = Range::any()) const;
  long long getInt(const std::string& key, long long fallback, Range range = Range::any()) const;
  long long requireInt(const std::string& key, Range range = Range::any()) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed = {}) const;
  std::string requireString(const std::string& key,
                            const std::vector<std::string>& allowed = {}) const;
  // A non-empty list of [x, y] pairs of finite numbers.
  std::vector<std::array<double, 2>> requirePoints(const std::string& key) const;
  // A non-empty list of rows of `width` finite numbers; `form` names them in errors
  // ("[t, vx, vy, wz]").
  std::vector<std::vector<double>> requireRows(const std::string& key, const std::string& form,
                                               size_t width) const;
  // A fixed-length list of finite numbers.
  std::vector<double> getNumbers(const std::string& key, const std::vector<double>& fallback,
                                 size_t count, Range range = Range::any()) const;

  // A present value of any kind, as YAML text.
  ConfigValue requireValue(const std::string& key) const;
  // A non-empty list whose items are values of any kind.
  std::vector<ConfigValue> requireValueList(const std::string& key) const;

  // Rejects keys that no getter asked for.
  void done() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return source_->file; }
  // The parsed YAML, overrides applied: for tools that write a changed copy of a file.
  YAML::Node tree() const { return YAML::Clone(node_); }

 private:
  ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const ConfigSource> source);
  std::string keyPath(const std::string& key) const;
  std::string location(const std::string& key) const;
  YAML::Node value(const std::string& key) const;
  double toDouble(const std::string& key, const YAML::Node& node, Range range) const;
  void checkRange(const std::string& key, double v, Range range) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const ConfigSource> source_;
  mutable std::set<std::string> asked_;
};

}  // namespace slamsim::config

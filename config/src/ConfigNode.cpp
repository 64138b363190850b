#include "config/ConfigNode.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slamsim::config {
namespace {

std::string markText(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// Maps may not repeat a key: YAML says so, and yaml-cpp would silently keep the first.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      const std::string full = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) {
        throw ConfigError(markText(file, entry.first.Mark()) + ": " + full + ": duplicate key");
      }
      rejectDuplicateKeys(entry.second, full, file);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      rejectDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file);
    }
  }
}

void applyOverride(YAML::Node root, const std::string& text, ConfigSource& source) {
  const std::string where = "--set " + text;
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(where + ": expected key.path=value");
  }
  const std::string key_path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream split(key_path);
  for (std::string part; std::getline(split, part, '.');) {
    if (part.empty()) throw ConfigError(where + ": empty component in key path");
    parts.push_back(part);
  }
  if (key_path.back() == '.') throw ConfigError(where + ": empty component in key path");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(where + ": value is not valid YAML: " + e.msg);
  }
  YAML::Node cursor;
  cursor.reset(root);
  std::string walked;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (i ? "." : "") + parts[i];
    YAML::Node next = cursor[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cursor[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cursor[parts[i]]);
    } else if (!next.IsMap()) {
      throw ConfigError(where + ": " + walked + " is not a section");
    }
    cursor.reset(next);
  }
  cursor[parts.back()] = value;
  source.overrides[key_path] = where;
}

ConfigNode parse(const std::string& text, const std::string& file,
                 const std::vector<std::string>& overrides,
                 ConfigNode (*make)(YAML::Node, std::shared_ptr<const ConfigSource>)) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(markText(file, e.mark) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": YAML error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(markText(file, root.Mark()) + ": expected a mapping");
  rejectDuplicateKeys(root, "", file);
  auto source = std::make_shared<ConfigSource>();
  source->file = file;
  for (const std::string& o : overrides) applyOverride(root, o, *source);
  return make(root, source);
}

std::string yamlText(const YAML::Node& node) {
  // A quoted scalar ("#x", "a: b") keeps its quotes, so it reads back as the same string.
  if (node.IsScalar() && node.Tag() == "!") {
    YAML::Emitter out;
    out << YAML::DoubleQuoted << node.Scalar();
    return out.c_str();
  }
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

std::string formatNumber(double v) {
  // Whole numbers a double holds exactly (integer keys' bounds among them) print every digit,
  // so a range or a refused value reads as the integer it is.
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9.007199254740992e15) {
    return std::to_string(static_cast<long long>(v));
  }
  std::ostringstream out;
  out << v;
  return out.str();
}

void ConfigValue::fail(const std::string& problem) const {
  throw ConfigError(where + ": " + path + ": " + problem);
}

bool Range::contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " +
           formatNumber(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + formatNumber(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + formatNumber(hi);
  return "must be a finite number";
}

ConfigNode::ConfigNode(YAML::Node node, std::string path,
                       std::shared_ptr<const ConfigSource> source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {}

ConfigNode ConfigNode::loadFile(const std::string& path,
                                const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path + ": cannot read file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read file");
  return loadString(text.str(), path, overrides);
}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& source_name,
                                  const std::vector<std::string>& overrides) {
  return parse(text, source_name, overrides,
               [](YAML::Node root, std::shared_ptr<const ConfigSource> source) {
                 return ConfigNode(root, "", std::move(source));
               });
}

std::string ConfigNode::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigNode::location(const std::string& key) const {
  const std::string full = keyPath(key);
  // An override of this key, or of a section above it, is where the value came from.
  for (std::string p = full;; p = p.substr(0, p.find_last_of('.'))) {
    const auto it = source_->overrides.find(p);
    if (it != source_->overrides.end()) return it->second;
    if (p.find('.') == std::string::npos) break;
  }
  if (node_.IsMap()) {
    for (const auto& entry : node_) {
      if (entry.first.Scalar() != key) continue;
      // A key without a place in the file was made by an override of a key below it
      // (`--set rout.speed=0.5` makes `rout`): name that override.
      if (entry.first.Mark().line < 0) {
        for (const auto& [path, text] : source_->overrides) {
          if (path.compare(0, full.size() + 1, full + ".") == 0) return text;
        }
      }
      return markText(source_->file, entry.first.Mark());
    }
  }
  return markText(source_->file, node_.Mark());
}

void ConfigNode::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(location(key) + ": " + keyPath(key) + ": " + problem);
}

YAML::Node ConfigNode::value(const std::string& key) const {
  asked_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) return entry.second;
  }
  return YAML::Node();
}

bool ConfigNode::has(const std::string& key) const {
  const YAML::Node v = value(key);
  return v.IsDefined() && !v.IsNull();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) {
    return ConfigNode(YAML::Node(YAML::NodeType::Map), keyPath(key), source_);
  }
  if (!v.IsMap()) fail(key, "expected a section (a mapping of keys)");
  return ConfigNode(v, keyPath(key), source_);
}

ConfigNode ConfigNode::requireChild(const std::string& key) const {
  if (!has(key)) fail(key, "missing required section");
  return child(key);
}

std::vector<ConfigNode> ConfigNode::requireSectionList(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail(key, "missing required key");
  if (!v.IsSequence() || v.size() == 0) fail(key, "expected a non-empty list of sections");
  std::vector<ConfigNode> items;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!v[i].IsMap()) fail(item, "expected a section (a mapping of keys)");
    items.push_back(ConfigNode(v[i], keyPath(item), source_));
  }
  return items;
}

ConfigValue ConfigNode::requireValue(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail(key, "missing required key");
  return {yamlText(v), v.IsScalar(), v.IsSequence(), location(key), keyPath(key)};
}

std::vector<ConfigValue> ConfigNode::requireValueList(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail(key, "missing required key");
  if (!v.IsSequence() || v.size() == 0) fail(key, "expected a non-empty list of values");
  std::vector<ConfigValue> items;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string where =
        v[i].Mark().is_null() ? location(key) : markText(source_->file, v[i].Mark());
    if (v[i].IsNull()) {
      throw ConfigError(where + ": " + keyPath(key) + "[" + std::to_string(i) +
                        "]: the value is empty (null)");
    }
    items.push_back({yamlText(v[i]), v[i].IsScalar(), v[i].IsSequence(), where,
                     keyPath(key) + "[" + std::to_string(i) + "]"});
  }
  return items;
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap()) {
    for (const auto& entry : node_) out.push_back(entry.first.Scalar());
  }
  return out;
}

void ConfigNode::checkRange(const std::string& key, double v, Range range) const {
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + formatNumber(v));
  if (!range.contains(v)) fail(key, range.describe() + ", got " + formatNumber(v));
}

double ConfigNode::toDouble(const std::string& key, const YAML::Node& node, Range range) const {
  if (!node.IsScalar()) fail(key, "expected a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + node.Scalar() + "'");
  }
  checkRange(key, v, range);
  return v;
}

double ConfigNode::getDouble(const std::string& key, double fallback, Range range) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  return toDouble(key, v, range);
}

double ConfigNode::requireDouble(const std::string& key, Range range) const {
  if (!has(key)) fail(key, "missing required key");
  return getDouble(key, 0.0, range);
}

long long ConfigNode::getInt(const std::string& key, long long fallback, Range range) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  if (!v.IsScalar()) fail(key, "expected an integer");
  long long n = 0;
  try {
    n = v.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer, got '" + v.Scalar() + "'");
  }
  checkRange(key, static_cast<double>(n), range);
  return n;
}

long long ConfigNode::requireInt(const std::string& key, Range range) const {
  if (!has(key)) fail(key, "missing required key");
  return getInt(key, 0, range);
}

bool ConfigNode::getBool(const std::string& key, bool fallback) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  if (!v.IsScalar()) fail(key, "expected true or false");
  try {
    return v.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + v.Scalar() + "'");
  }
}

std::string ConfigNode::getString(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  if (!v.IsScalar()) fail(key, "expected a string");
  const std::string s = v.Scalar();
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& a : allowed) {
      ok = ok || a == s;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) fail(key, "unknown value '" + s + "' (expected one of: " + list + ")");
  }
  return s;
}

std::string ConfigNode::requireString(const std::string& key,
                                      const std::vector<std::string>& allowed) const {
  if (!has(key)) fail(key, "missing required key");
  return getString(key, "", allowed);
}

std::vector<std::array<double, 2>> ConfigNode::requirePoints(const std::string& key) const {
  std::vector<std::array<double, 2>> points;
  for (const std::vector<double>& row : requireRows(key, "[x, y]", 2)) {
    points.push_back({row[0], row[1]});
  }
  return points;
}

std::vector<std::vector<double>> ConfigNode::requireRows(const std::string& key,
                                                         const std::string& form,
                                                         size_t width) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) fail(key, "missing required key");
  const std::string noun = width == 2 ? "point" : "row";
  if (!v.IsSequence()) fail(key, "expected a list of " + form + " " + noun + "s");
  if (v.size() == 0) fail(key, "must list at least one " + form + " " + noun);
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!v[i].IsSequence() || v[i].size() != width) fail(item, "expected a " + noun + " " + form);
    std::vector<double> row;
    for (size_t c = 0; c < width; ++c) row.push_back(toDouble(item, v[i][c], Range::any()));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<double> ConfigNode::getNumbers(const std::string& key,
                                           const std::vector<double>& fallback, size_t count,
                                           Range range) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  if (!v.IsSequence() || v.size() != count) {
    fail(key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i) out.push_back(toDouble(key, v[i], range));
  return out;
}

void ConfigNode::done() const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (asked_.count(key) == 0) fail(key, "unknown key");
  }
}

}  // namespace slamsim::config

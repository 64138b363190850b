#include <gtest/gtest.h>

#include "config/ConfigFields.h"

namespace slamsim::config {
namespace {

enum class Mode { kFast, kExact };

struct Inner {
  double sigma = 0.5;
  template <class Fields>
  void fields(Fields& f) {
    f("sigma", sigma, Range::positive());
  }
};

struct Outer {
  int count = 3;
  bool flag = false;
  std::string name = "a";
  Mode mode = Mode::kFast;
  Inner inner;
  template <class Fields>
  void fields(Fields& f) {
    f("count", count, Range::closed(1, 10));
    f("flag", flag);
    f("name", name, std::vector<std::string>{"a", "b"});
    f.choice("mode", mode, {{"fast", Mode::kFast}, {"exact", Mode::kExact}});
    f.section("inner", inner);
  }
};

template <class Settings = Outer>
Settings read(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const ConfigNode node = ConfigNode::loadString(yaml, "t.yaml", overrides);
  Settings out;
  readFields(node, out);
  node.done();
  return out;
}

TEST(ConfigFieldsTest, DefaultsWhenAbsentValuesWhenGiven) {
  const Outer d = read("{}");
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.mode, Mode::kFast);
  const Outer o = read("count: 7\nflag: true\nname: b\nmode: exact\ninner: {sigma: 0.25}\n");
  EXPECT_EQ(o.count, 7);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.name, "b");
  EXPECT_EQ(o.mode, Mode::kExact);
  EXPECT_EQ(o.inner.sigma, 0.25);
}

TEST(ConfigFieldsTest, EchoIsInFieldOrderWithNestedSections) {
  const nlohmann::ordered_json j = echoFields(read("mode: exact\n"));
  EXPECT_EQ(j.dump(),
            R"({"count":3,"flag":false,"name":"a","mode":"exact","inner":{"sigma":0.5}})");
}

// read -> echo -> read gives the same settings (the echo is valid YAML, being JSON).
TEST(ConfigFieldsTest, EchoReadsBackToTheSameSettings) {
  const Outer first = read("count: 9\nname: b\nmode: exact\ninner: {sigma: 0.125}\n");
  const std::string echoed = echoFields(first).dump();
  const Outer second = read(echoed);
  EXPECT_EQ(echoFields(second).dump(), echoed);
}

TEST(ConfigFieldsTest, BadValuesNameTheKeyPath) {
  try {
    read("inner: {sigma: -1}\n");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inner.sigma"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("mode: slow\n"), ConfigError);
  EXPECT_THROW(read("count: 11\n"), ConfigError);
  EXPECT_THROW(read("typo: 1\n"), ConfigError);
  EXPECT_THROW(read("inner: {typo: 1}\n"), ConfigError);
  EXPECT_THROW(read("{}", {"count=x"}), ConfigError);
}

// A nested section whose keys are members of the struct itself, and a free-form string.
struct Flat {
  std::string mount = "lidar";
  double sigma = 0.0;
  double dropout = 0.0;
  template <class Fields>
  void fields(Fields& f) {
    f("mount", mount);
    f.group("noise", [&](auto& noise) {
      noise("sigma", sigma, Range::nonNegative());
      noise("dropout", dropout, Range::closed(0.0, 1.0));
    });
  }
};

TEST(ConfigFieldsTest, GroupReadsAndEchoesANestedSectionOfOwnMembers) {
  const Flat f = read<Flat>("mount: top\nnoise: {dropout: 0.5}\n");
  EXPECT_EQ(f.mount, "top");
  EXPECT_EQ(f.dropout, 0.5);
  const std::string echoed = echoFields(f).dump();
  EXPECT_EQ(echoed, R"({"mount":"top","noise":{"sigma":0.0,"dropout":0.5}})");
  EXPECT_EQ(echoFields(read<Flat>(echoed)).dump(), echoed);
  EXPECT_EQ(echoFields(read<Flat>("{}")).dump(),
            R"({"mount":"lidar","noise":{"sigma":0.0,"dropout":0.0}})");
  try {
    read<Flat>("noise: {sigma: -1}\n");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.sigma: must be >= 0"), std::string::npos);
  }
  EXPECT_THROW(read<Flat>("noise: {typo: 1}\n"), ConfigError);
}

// A path and a box: a list of [x, y] points and a fixed-length list of numbers.
struct Shape {
  std::vector<std::array<double, 2>> path{{0.0, 0.0}, {1.0, 0.0}};
  std::array<double, 3> size{1.0, 2.0, 3.0};
  template <class Fields>
  void fields(Fields& f) {
    f("path", path);
    f("size", size, Range::positive());
  }
};

TEST(ConfigFieldsTest, PointListsAndFixedListsReadAndEcho) {
  EXPECT_EQ(echoFields(read<Shape>("{}")).dump(),
            R"({"path":[[0.0,0.0],[1.0,0.0]],"size":[1.0,2.0,3.0]})");
  const Shape s = read<Shape>("path: [[1, 2], [3, 4], [5, 6]]\nsize: [0.5, 0.25, 4]\n");
  EXPECT_EQ(s.path.size(), 3u);
  EXPECT_EQ(s.path[2][1], 6.0);
  EXPECT_EQ(s.size[1], 0.25);
  const std::string echoed = echoFields(s).dump();
  EXPECT_EQ(echoFields(read<Shape>(echoed)).dump(), echoed);
  auto messageOf = [](const std::string& yaml) {
    try {
      read<Shape>(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(messageOf("path: [[1, 2], [3]]\n").find("path[1]: expected a point [x, y]"),
            std::string::npos);
  EXPECT_NE(messageOf("size: [1, 2]\n").find("size: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(messageOf("size: [1, 0, 2]\n").find("size: must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace slamsim::config

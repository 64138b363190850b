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

// A list of rows converted to items, a list of sections, a required key and an optional one.
struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Stop {
  int at = 0;
  double wait = 1.0;
  template <class Fields>
  void fields(Fields& f) {
    f.required("at", at, Range::nonNegative());
    f("wait", wait, Range::positive());
  }
};

struct Path {
  std::vector<Point> points;
  std::vector<Stop> stops;
  std::optional<double> yaw;
  template <class Fields>
  void fields(Fields& f) {
    f.rows(
        "points", points, "[x, y]",
        [](const Point& p) {
          return std::array<double, 2>{p.x, p.y};
        },
        [](const std::array<double, 2>& r) {
          return Point{r[0], r[1]};
        });
    f.optional("yaw", yaw, Range::closed(-1.0, 1.0));
    f.sections("stops", stops);
  }
};

std::string errorOf(const std::string& yaml) {
  try {
    read<Path>(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigFieldsTest, RowsSectionsAndOptionalKeysReadAndEcho) {
  const Path p = read<Path>("points: [[1, 2], [3, 4.5]]\nyaw: 0\nstops: [{at: 1}]\n");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1].y, 4.5);
  EXPECT_EQ(p.yaw, 0.0);
  ASSERT_EQ(p.stops.size(), 1u);
  EXPECT_EQ(p.stops[0].at, 1);
  const std::string echoed = echoFields(p).dump();
  EXPECT_EQ(echoed, R"({"points":[[1.0,2.0],[3.0,4.5]],"yaw":0.0,"stops":[{"at":1,"wait":1.0}]})");
  EXPECT_EQ(echoFields(read<Path>(echoed)).dump(), echoed);
  // Unset and empty are not echoed, and read back as unset and empty.
  const Path bare = read<Path>("points: [[1, 2]]\n");
  EXPECT_FALSE(bare.yaw.has_value());
  EXPECT_TRUE(bare.stops.empty());
  EXPECT_EQ(echoFields(bare).dump(), R"({"points":[[1.0,2.0]]})");
}

TEST(ConfigFieldsTest, BadRowsAndSectionsNameTheirItem) {
  EXPECT_EQ(errorOf("{}"), "t.yaml:1:1: points: missing required key");
  EXPECT_EQ(errorOf("points: []"), "t.yaml:1:1: points: must list at least one [x, y] point");
  EXPECT_EQ(errorOf("points: [[1, 2], [3]]"), "t.yaml:1:1: points[1]: expected a point [x, y]");
  EXPECT_EQ(errorOf("points: [[1, 2]]\nstops: []"),
            "t.yaml:2:1: stops: expected a non-empty list of sections");
  EXPECT_EQ(errorOf("points: [[1, 2]]\nstops: [{wait: 2}]"),
            "t.yaml:2:9: stops[0].at: missing required key");
  EXPECT_EQ(errorOf("points: [[1, 2]]\nstops: [{at: 1, typo: 2}]"),
            "t.yaml:2:17: stops[0].typo: unknown key");
  EXPECT_EQ(errorOf("points: [[1, 2]]\nyaw: 2"), "t.yaml:2:1: yaw: must be in [-1, 1], got 2");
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

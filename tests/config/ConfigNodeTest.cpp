#include <gtest/gtest.h>

#include "config/ConfigNode.h"

namespace slamsim::config {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigNodeTest, ReadsValuesAndDefaults) {
  const ConfigNode root = ConfigNode::loadString("a: 1.5\nsec: {n: 3, flag: true}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(root.getDouble("a", 0.0), 1.5);
  EXPECT_DOUBLE_EQ(root.getDouble("missing", 7.0), 7.0);
  const ConfigNode sec = root.child("sec");
  EXPECT_EQ(sec.getInt("n", 0), 3);
  EXPECT_TRUE(sec.getBool("flag", false));
  EXPECT_NO_THROW(sec.done());
  EXPECT_NO_THROW(root.done());
}

TEST(ConfigNodeTest, ValuesComeBackAsYamlTextWithTheirPlace) {
  const ConfigNode root = ConfigNode::loadString(
      "v: [0.010, graph, {rate: 200, noise: {a: 1}}, [1, 2]]\ns: {x: 1}\n", "t.yaml");
  const std::vector<ConfigValue> items = root.requireValueList("v");
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].text, "0.010");  // as written, not re-formatted
  EXPECT_TRUE(items[0].scalar);
  EXPECT_EQ(items[1].text, "graph");
  EXPECT_EQ(items[2].text, "{rate: 200, noise: {a: 1}}");
  EXPECT_FALSE(items[2].scalar);
  EXPECT_EQ(items[3].text, "[1, 2]");
  EXPECT_EQ(items[1].where, "t.yaml:1:12");
  EXPECT_EQ(items[1].path, "v[1]");
  EXPECT_EQ(errorOf([&] { items[1].fail("bad"); }), "t.yaml:1:12: v[1]: bad");
  const ConfigValue section = root.requireValue("s");
  EXPECT_EQ(section.text, "{x: 1}");
  EXPECT_EQ(section.where, "t.yaml:2:1");
  EXPECT_NE(errorOf([&] { root.requireValue("missing"); }).find("missing required key"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { root.requireValueList("s"); }).find("expected a non-empty list"),
            std::string::npos);
  EXPECT_NO_THROW(root.done());
}

TEST(ConfigNodeTest, ValueListsKeepQuotesAndRejectNulls) {
  const ConfigNode root =
      ConfigNode::loadString("q: ['#x', \"a: b\", plain]\nn: [1, ~]\n", "t.yaml");
  const std::vector<ConfigValue> q = root.requireValueList("q");
  EXPECT_EQ(q[0].text, "\"#x\"");
  EXPECT_EQ(q[1].text, "\"a: b\"");
  EXPECT_EQ(q[2].text, "plain");
  EXPECT_EQ(errorOf([&] { root.requireValueList("n"); }),
            "t.yaml:2:8: n[1]: the value is empty (null)");
}

TEST(ConfigNodeTest, UnknownKeyNamesFileLineAndPath) {
  const ConfigNode root = ConfigNode::loadString("a: 1\nsec:\n  n: 3\n  typo: 4\n", "t.yaml");
  const ConfigNode sec = root.child("sec");
  sec.getInt("n", 0);
  EXPECT_EQ(errorOf([&] { sec.done(); }), "t.yaml:4:3: sec.typo: unknown key");
}

TEST(ConfigNodeTest, WrongTypeAndRange) {
  const ConfigNode root = ConfigNode::loadString("a: abc\nb: -1\nc: .nan\n", "t.yaml");
  EXPECT_EQ(errorOf([&] { root.getDouble("a", 0.0); }),
            "t.yaml:1:1: a: expected a number, got 'abc'");
  EXPECT_EQ(errorOf([&] { root.getDouble("b", 0.0, Range::positive()); }),
            "t.yaml:2:1: b: must be > 0, got -1");
  EXPECT_NE(errorOf([&] { root.getDouble("c", 0.0); }).find("finite"), std::string::npos);
}

TEST(ConfigNodeTest, DuplicateKeyIsAnError) {
  EXPECT_EQ(errorOf([] { ConfigNode::loadString("a: 1\nb: 2\na: 3\n", "t.yaml"); }),
            "t.yaml:3:1: a: duplicate key");
}

TEST(ConfigNodeTest, SyntaxErrorHasLine) {
  const std::string e = errorOf([] { ConfigNode::loadString("a: [1, 2\nb: 3\n", "t.yaml"); });
  EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ConfigNodeTest, OverridesReplaceAndCreateKeys) {
  const ConfigNode root =
      ConfigNode::loadString("route: {speed: 0.4}\n", "t.yaml", {"route.speed=0.7", "x.y=[1, 2]"});
  EXPECT_DOUBLE_EQ(root.child("route").getDouble("speed", 0.0), 0.7);
  EXPECT_EQ(root.child("x").getNumbers("y", {}, 2), (std::vector<double>{1.0, 2.0}));
}

TEST(ConfigNodeTest, ErrorsInOverriddenValuesNameTheOverride) {
  const ConfigNode root =
      ConfigNode::loadString("route: {speed: 0.4}\n", "t.yaml", {"route.speed=-2"});
  EXPECT_EQ(errorOf([&] { root.child("route").getDouble("speed", 0.0, Range::positive()); }),
            "--set route.speed=-2: route.speed: must be > 0, got -2");
}

// A typo in an override's path makes a key the file never had: the error names the override.
TEST(ConfigNodeTest, UnknownKeyMadeByAnOverrideNamesTheOverride) {
  const ConfigNode root =
      ConfigNode::loadString("route: {speed: 1}\n", "t.yaml", {"rout.speed=0.5"});
  root.child("route").getDouble("speed", 0.0);
  EXPECT_EQ(errorOf([&] { root.done(); }), "--set rout.speed=0.5: rout: unknown key");
  const ConfigNode nested =
      ConfigNode::loadString("route: {speed: 1}\n", "t.yaml", {"route.sped=0.5"});
  const ConfigNode route = nested.child("route");
  route.getDouble("speed", 0.0);
  EXPECT_EQ(errorOf([&] { route.done(); }), "--set route.sped=0.5: route.sped: unknown key");
}

TEST(ConfigNodeTest, MalformedOverride) {
  EXPECT_NE(errorOf([] { ConfigNode::loadString("a: 1\n", "t.yaml", {"novalue"}); }), "");
  EXPECT_NE(
      errorOf([] { ConfigNode::loadString("a: 1\n", "t.yaml", {"a.b=1"}); }).find("not a section"),
      std::string::npos);
}

TEST(ConfigNodeTest, PointsMustBePairs) {
  const ConfigNode root = ConfigNode::loadString("p: [[1, 2], [3]]\nq: []\n", "t.yaml");
  EXPECT_NE(errorOf([&] { root.requirePoints("p"); }).find("p[1]: expected a point"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { root.requirePoints("q"); }).find("at least one"), std::string::npos);
}

TEST(ConfigNodeTest, UnreadableFile) {
  EXPECT_NE(errorOf([] { ConfigNode::loadFile("/nonexistent/x.yaml", {}); }).find("cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace slamsim::config

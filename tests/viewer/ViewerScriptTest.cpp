#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "viewer/ViewerScript.h"

namespace slamsim::viewer {
namespace {

std::string errorOf(const std::string& text) {
  try {
    ViewerScript::parse(text, "s.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ViewerScriptTest, ReadsEveryActionWithItsTimeAndLine) {
  const ViewerScript s = ViewerScript::parse(
      "# drive forward\n1.0 press w\n3 release W   # stop\n\n3.5 tap space\n4 screenshot a.png\n"
      "4 quit\n",
      "s.txt");
  ASSERT_EQ(s.events().size(), 5u);
  EXPECT_EQ(s.events()[0].kind, ScriptEvent::Kind::kPress);
  EXPECT_EQ(s.events()[0].key, GLFW_KEY_W);
  EXPECT_EQ(s.events()[0].line, 2);
  EXPECT_EQ(s.events()[1].kind, ScriptEvent::Kind::kRelease);
  EXPECT_EQ(s.events()[2].key, GLFW_KEY_SPACE);
  EXPECT_EQ(s.events()[3].file, "a.png");
  EXPECT_EQ(s.events()[4].kind, ScriptEvent::Kind::kQuit);
  EXPECT_EQ(s.events()[4].time, 4.0);
}

TEST(ViewerScriptTest, KeyNamesCoverLettersDigitsFunctionAndNamedKeys) {
  EXPECT_EQ(ViewerScript::keyCode("a"), GLFW_KEY_A);
  EXPECT_EQ(ViewerScript::keyCode("7"), GLFW_KEY_7);
  EXPECT_EQ(ViewerScript::keyCode("F12"), GLFW_KEY_F12);
  EXPECT_EQ(ViewerScript::keyCode("up"), GLFW_KEY_UP);
  EXPECT_EQ(ViewerScript::keyCode("PLUS"), GLFW_KEY_EQUAL);
  EXPECT_EQ(ViewerScript::keyCode("nope"), -1);
  EXPECT_EQ(ViewerScript::keyNames().rfind("A-Z, 0-9, F1-F12, ", 0), 0u);
  EXPECT_NE(ViewerScript::keyNames().find("UP"), std::string::npos);
}

TEST(ViewerScriptTest, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(errorOf("soon press W\n"), "s.txt:1: 'soon' is not a time in seconds");
  EXPECT_EQ(errorOf("1 press W\n0.5 release W\n"),
            "s.txt:2: events must not go back in time (0.5 s after 1 s)");
  EXPECT_EQ(errorOf("1 jump\n"),
            "s.txt:1: unknown action 'jump' (press, release, tap, screenshot, quit)");
  EXPECT_EQ(errorOf("1 press\n"), "s.txt:1: press needs a key name");
  EXPECT_NE(errorOf("1 press SHIFTY\n").find("s.txt:1: unknown key 'SHIFTY' (known: A-Z"),
            std::string::npos);
  EXPECT_EQ(errorOf("1 quit now\n"), "s.txt:1: quit takes no argument");
  EXPECT_EQ(errorOf("1 press W extra\n"), "s.txt:1: unexpected 'extra'");
  EXPECT_EQ(errorOf("-1 quit\n"), "s.txt:1: the time must be a finite number >= 0");
  EXPECT_EQ(errorOf("1\n"), "s.txt:1: an action must follow the time");
  EXPECT_THROW(ViewerScript::load("/nonexistent/script.txt"), std::invalid_argument);
}

TEST(ViewerScriptTest, CursorHandsOutEachEventOnceWhenDue) {
  const ViewerScript s = ViewerScript::parse("1 press W\n1 press A\n2 quit\n", "s.txt");
  ScriptCursor cursor(&s);
  EXPECT_TRUE(cursor.due(0.5).empty());
  EXPECT_EQ(cursor.nextTime(), 1.0);
  EXPECT_EQ(cursor.due(0.9999999).size(), 2u);  // a step time a hair short still counts
  EXPECT_TRUE(cursor.due(1.5).empty());
  EXPECT_EQ(cursor.due(2.0).size(), 1u);
  EXPECT_LT(cursor.nextTime(), 0.0);
  ScriptCursor none(nullptr);
  EXPECT_FALSE(none.active());
  EXPECT_TRUE(none.due(10.0).empty());
}

}  // namespace
}  // namespace slamsim::viewer

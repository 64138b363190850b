#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/G2oFile.h"

namespace slamsim::core {
namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// Three vertices chained by odometry plus one closure, with numbers that %.6g would round
// (thirds, pi, tiny and negative values) and a full, non-diagonal information.
PoseGraph2d awkwardGraph() {
  PoseGraph2d graph;
  graph.addVertex({0.0, 0.0, 0.0});
  graph.addVertex({1.0 / 3.0, -2.0 / 7.0, M_PI - 1e-12});
  graph.addVertex({1e-300, 123456.789012345678, -M_PI});
  Eigen::Matrix3d information;
  information << 400.0, 0.1, -0.2, 0.1, 300.0 / 7.0, 1e-9, -0.2, 1e-9, 2500.0;
  graph.addEdge({0, 1, {1.0 / 3.0, -2.0 / 7.0, M_PI - 1e-12}, information, false});
  graph.addEdge({1, 2, {0.1, 0.2, 0.3}, Eigen::Matrix3d::Identity(), false});
  graph.addEdge({2, 0, {-0.5, 1e-17, 1.0}, 2.0 * Eigen::Matrix3d::Identity(), true});
  return graph;
}

// readG2o reads files only: the text goes to a temporary file `name` first.
PoseGraph2d readG2oText(const std::string& name, const std::string& contents) {
  const std::string path = tempPath(name);
  writeFileAtomically(path, contents);
  return readG2o(path);
}

std::string errorOf(const std::string& name, const std::string& contents) {
  try {
    readG2oText(name, contents);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(G2oFileTest, FormatIsVertexSe2ThenEdgeSe2WithUpperTriangle) {
  PoseGraph2d graph;
  graph.addVertex({0.0, 0.0, 0.0});
  graph.addVertex({1.5, -2.0, 0.25});
  Eigen::Matrix3d information;
  information << 1.0, 2.0, 3.0, 2.0, 5.0, 6.0, 3.0, 6.0, 10.0;
  graph.addEdge({0, 1, {1.5, -2.0, 0.25}, information, false});
  EXPECT_EQ(formatG2o(graph),
            "VERTEX_SE2 0 0 0 0\n"
            "VERTEX_SE2 1 1.5 -2 0.25\n"
            "EDGE_SE2 0 1 1.5 -2 0.25 1 2 3 5 6 10\n");
}

TEST(G2oFileTest, WriteThenReadGivesTheSameGraphBitForBit) {
  const PoseGraph2d graph = awkwardGraph();
  const std::string path = tempPath("round_trip.g2o");
  writeG2o(path, graph);
  const PoseGraph2d back = readG2o(path);
  ASSERT_EQ(back.vertexCount(), graph.vertexCount());
  ASSERT_EQ(back.edgeCount(), graph.edgeCount());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.vertex(i).x, graph.vertex(i).x) << i;
    EXPECT_EQ(back.vertex(i).y, graph.vertex(i).y) << i;
    EXPECT_EQ(back.vertex(i).yaw, graph.vertex(i).yaw) << i;
  }
  for (std::size_t k = 0; k < graph.edgeCount(); ++k) {
    const PoseGraphEdge& a = graph.edges()[k];
    const PoseGraphEdge& b = back.edges()[k];
    EXPECT_EQ(b.from, a.from) << k;
    EXPECT_EQ(b.to, a.to) << k;
    EXPECT_EQ(b.measurement.x, a.measurement.x) << k;
    EXPECT_EQ(b.measurement.y, a.measurement.y) << k;
    EXPECT_EQ(b.measurement.yaw, a.measurement.yaw) << k;
    EXPECT_EQ(b.information, a.information) << k;
    // Not stored in the file: inferred from the vertex ids, which match here.
    EXPECT_EQ(b.loop_closure, a.loop_closure) << k;
  }
  EXPECT_EQ(formatG2o(back), formatG2o(graph));
}

TEST(G2oFileTest, LoopClosureFlagIsInferredFromNonConsecutiveIds) {
  const PoseGraph2d graph =
      readG2oText("flags.g2o",
                  "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 2 0 0\n"
                  "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n"
                  "EDGE_SE2 2 1 -1 0 0 1 0 0 1 0 1\n"
                  "EDGE_SE2 0 2 2 0 0 1 0 0 1 0 1\n");
  ASSERT_EQ(graph.edgeCount(), 3u);
  EXPECT_FALSE(graph.edges()[0].loop_closure);
  EXPECT_FALSE(graph.edges()[1].loop_closure);
  EXPECT_TRUE(graph.edges()[2].loop_closure);
}

TEST(G2oFileTest, SkipsCommentsBlankLinesAndOtherTags) {
  const PoseGraph2d graph = readG2oText("other_tags.g2o",
                                        "# written by hand\n\n"
                                        "VERTEX_SE2 0 0 0 0\n"
                                        "FIX 0\n"
                                        "VERTEX_XY 7 1 2\n"
                                        "  VERTEX_SE2\t1 1 0 0.5  \r\n"
                                        "EDGE_SE2_XY 0 7 1 2 1 0 1\n"
                                        "EDGE_SE2 0 1 1 0 0.5 1 0 0 1 0 1\n");
  ASSERT_EQ(graph.vertexCount(), 2u);
  ASSERT_EQ(graph.edgeCount(), 1u);
  EXPECT_EQ(graph.vertex(1).yaw, 0.5);
}

TEST(G2oFileTest, VerticesAreRenumberedInAscendingFileId) {
  // Edges may come before the vertices they join, and ids need not start at 0.
  const PoseGraph2d graph = readG2oText("ids.g2o",
                                        "EDGE_SE2 10 20 1 0 0 1 0 0 1 0 1\n"
                                        "VERTEX_SE2 20 1 0 0\n"
                                        "VERTEX_SE2 10 0 0 0\n");
  ASSERT_EQ(graph.vertexCount(), 2u);
  EXPECT_EQ(graph.vertex(0).x, 0.0);
  EXPECT_EQ(graph.vertex(1).x, 1.0);
  EXPECT_EQ(graph.edges()[0].from, 0);
  EXPECT_EQ(graph.edges()[0].to, 1);
  EXPECT_FALSE(graph.edges()[0].loop_closure);
}

TEST(G2oFileTest, MalformedLinesNameFileAndLine) {
  const std::string vertices = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";
  struct Case {
    std::string contents;
    std::string expected;  // in the message, after "file:line"
  };
  const Case cases[] = {
      {vertices + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1x\n", ":3: expected a finite number, got '1x'"},
      {vertices + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0\n", ":3: expected 12 fields"},
      {vertices + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1 1\n", ":3: expected 12 fields"},
      {"VERTEX_SE2 0 0 0\n", ":1: expected 5 fields"},
      {"VERTEX_SE2 0.5 0 0 0\n", ":1: expected an integer id, got '0.5'"},
      {"VERTEX_SE2 0 0 nan 0\n", ":1: expected a finite number, got 'nan'"},
      {vertices + "\nEDGE_SE2 0 5 1 0 0 1 0 0 1 0 1\n", ":4: edge refers to unknown vertex 5"},
      {vertices + "VERTEX_SE2 1 2 0 0\n", ":3: vertex 1 already defined at "},
      {vertices + "EDGE_SE2 1 1 1 0 0 1 0 0 1 0 1\n", ":3: edge joins vertex 1 to itself"},
      {vertices + "EDGE_SE2 0 1 1 0 0 1 0 0 -1 0 1\n", ":3: information is not positive definite"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const std::string name = "bad" + std::to_string(n++) + ".g2o";
    const std::string message = errorOf(name, c.contents);
    EXPECT_NE(message.find(name + c.expected), std::string::npos)
        << "contents:\n"
        << c.contents << "message: " << message;
  }
}

TEST(G2oFileTest, MissingFileIsAnIoError) {
  EXPECT_THROW(readG2o(tempPath("does_not_exist.g2o")), IoError);
  EXPECT_THROW(writeG2o("/nonexistent-dir/graph.g2o", PoseGraph2d()), IoError);
}

}  // namespace
}  // namespace slamsim::core

#include "slam_core/io/G2oFile.h"

#include <Eigen/Cholesky>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {
namespace {

constexpr int kVertexFields = 5;  // tag id x y theta
constexpr int kEdgeFields = 12;   // tag from to dx dy dtheta + 6 information entries

std::vector<std::string> splitFields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  std::string field;
  while (in >> field) fields.push_back(field);
  return fields;
}

// Parses fields of one line, throwing IoError that names "path:line".
class FieldParser {
 public:
  FieldParser(const std::vector<std::string>& fields, std::string where)
      : fields_(fields), where_(std::move(where)) {}

  void expectCount(int count, const char* layout) const {
    if (fields_.size() != static_cast<std::size_t>(count)) {
      fail("expected " + std::to_string(count) + " fields `" + layout + "`, got " +
           std::to_string(fields_.size()));
    }
  }
  double number(std::size_t i) const {
    const char* text = fields_[i].c_str();
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(value)) {
      fail("expected a finite number, got '" + fields_[i] + "'");
    }
    return value;
  }
  int id(std::size_t i) const {
    const char* text = fields_[i].c_str();
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE || value < INT_MIN || value > INT_MAX) {
      fail("expected an integer id, got '" + fields_[i] + "'");
    }
    return static_cast<int>(value);
  }
  [[noreturn]] void fail(const std::string& what) const { throw IoError(where_ + ": " + what); }
  const std::string& where() const { return where_; }

 private:
  const std::vector<std::string>& fields_;
  std::string where_;
};

struct FileEdge {
  int from_id;
  int to_id;
  PoseGraphEdge edge;
  std::string where;
};

}  // namespace

std::string formatG2o(const PoseGraph2d& graph) {
  std::string out;
  out.reserve(graph.vertexCount() * 80 + graph.edgeCount() * 240);
  char line[512];
  for (std::size_t i = 0; i < graph.vertexCount(); ++i) {
    const Pose2& p = graph.vertices()[i];
    std::snprintf(line, sizeof(line), "VERTEX_SE2 %zu %.17g %.17g %.17g\n", i, p.x, p.y, p.yaw);
    out += line;
  }
  for (const PoseGraphEdge& e : graph.edges()) {
    const Pose2& m = e.measurement;
    const Eigen::Matrix3d& info = e.information;
    std::snprintf(line, sizeof(line),
                  "EDGE_SE2 %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", e.from,
                  e.to, m.x, m.y, m.yaw, info(0, 0), info(0, 1), info(0, 2), info(1, 1), info(1, 2),
                  info(2, 2));
    out += line;
  }
  return out;
}

void writeG2o(const std::string& path, const PoseGraph2d& graph) {
  writeFileAtomically(path, formatG2o(graph));
}

PoseGraph2d readG2o(const std::string& path) {
  std::istringstream in(readFile(path));
  // Ordered by file id, so renumbering does not depend on the order of the lines.
  std::map<int, std::pair<Pose2, std::string>> vertices;
  std::vector<FileEdge> edges;
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    const std::vector<std::string> fields = splitFields(text);
    if (fields.empty() || fields[0][0] == '#') continue;
    const FieldParser parse(fields, path + ":" + std::to_string(line_number));
    if (fields[0] == "VERTEX_SE2") {
      parse.expectCount(kVertexFields, "VERTEX_SE2 id x y theta");
      const int id = parse.id(1);
      const Pose2 pose{parse.number(2), parse.number(3), parse.number(4)};
      const auto [it, inserted] = vertices.emplace(id, std::make_pair(pose, parse.where()));
      if (!inserted) {
        parse.fail("vertex " + std::to_string(id) + " already defined at " + it->second.second);
      }
    } else if (fields[0] == "EDGE_SE2") {
      parse.expectCount(kEdgeFields, "EDGE_SE2 from to dx dy dtheta i11 i12 i13 i22 i23 i33");
      FileEdge e{parse.id(1), parse.id(2), {}, parse.where()};
      e.edge.measurement = {parse.number(3), parse.number(4), parse.number(5)};
      Eigen::Matrix3d& info = e.edge.information;
      info(0, 0) = parse.number(6);
      info(0, 1) = info(1, 0) = parse.number(7);
      info(0, 2) = info(2, 0) = parse.number(8);
      info(1, 1) = parse.number(9);
      info(1, 2) = info(2, 1) = parse.number(10);
      info(2, 2) = parse.number(11);
      if (info.llt().info() != Eigen::Success) parse.fail("information is not positive definite");
      if (e.from_id == e.to_id)
        parse.fail("edge joins vertex " + std::to_string(e.from_id) + " to itself");
      edges.push_back(std::move(e));
    }
  }

  PoseGraph2d graph;
  std::map<int, int> index_of_id;
  for (const auto& [id, vertex] : vertices) index_of_id[id] = graph.addVertex(vertex.first);
  for (FileEdge& e : edges) {
    for (const int id : {e.from_id, e.to_id}) {
      if (index_of_id.count(id) == 0) {
        throw IoError(e.where + ": edge refers to unknown vertex " + std::to_string(id));
      }
    }
    e.edge.from = index_of_id[e.from_id];
    e.edge.to = index_of_id[e.to_id];
    e.edge.loop_closure = std::abs(e.edge.to - e.edge.from) != 1;
    graph.addEdge(e.edge);
  }
  return graph;
}

}  // namespace slamsim::core

#include "sim/MujocoModel.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/MujocoAllocator.h"

namespace slamsim::sim {
namespace {

constexpr char kVirtualName[] = "slamsim_scene.xml";

// MuJoCo's default handlers print to stdout, append to MUJOCO_LOG.TXT in the working directory
// and, for errors, end the process. Here warnings while a model loads are kept for the loader
// (a NaN in the XML is only a warning to MuJoCo), later ones go to stderr, and errors become
// SimError, so bad input ends in one message and no stray files. MuJoCo's compiler throws
// through the engine the same way.
thread_local bool t_loading = false;
thread_local std::vector<std::string> t_warnings;

void onWarning(const char* message) {
  if (!t_loading) {
    std::fprintf(stderr, "warning: MuJoCo: %s\n", message);
  } else if (t_warnings.size() < 16) {
    t_warnings.emplace_back(message);
  }
}

// Collects MuJoCo's warnings for as long as it lives.
class LoadWarnings {
 public:
  LoadWarnings() {
    t_loading = true;
    t_warnings.clear();
  }
  ~LoadWarnings() { t_loading = false; }
  LoadWarnings(const LoadWarnings&) = delete;
  LoadWarnings& operator=(const LoadWarnings&) = delete;
};

[[noreturn]] void throwError(const char* message) {
  throw SimError(std::string("MuJoCo: ") + message);
}

void installMujocoHooks() {
  installMujocoAllocator();
  static const bool installed = [] {
    mju_user_warning = onWarning;
    mju_user_error = throwError;
    return true;
  }();
  (void)installed;
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Number after `key` in `line` (MuJoCo writes "line 4", "line = 4", "Line number=4").
int numberAfter(const std::string& line, const std::string& key) {
  size_t pos = line.find(key);
  if (pos == std::string::npos) return -1;
  pos += key.size();
  while (pos < line.size() && (line[pos] == ' ' || line[pos] == '=')) ++pos;
  if (pos >= line.size() || !std::isdigit(static_cast<unsigned char>(line[pos]))) return -1;
  return std::atoi(line.c_str() + pos);
}

// MuJoCo's load errors span several lines: the problem, then where it is ("Element 'geom',
// line 4", "Object name = a, id = 1, line = 3, column = -1", or TinyXML's "Error=NAME ...
// Line number=1"). Folded into one "FILE:LINE: problem (element 'geom')" line.
std::string describeLoadError(const std::string& file, const std::string& error) {
  std::istringstream lines(error);
  std::string problem;
  std::string context;
  int line_number = -1;
  for (std::string line; std::getline(lines, line);) {
    line = trimmed(line);
    if (line.empty()) continue;
    if (line.rfind("Element ", 0) == 0) {
      line_number = numberAfter(line, "line");
      context = "element " + trimmed(line.substr(8, line.find(',') - 8));
    } else if (line.rfind("Object name", 0) == 0) {
      line_number = numberAfter(line, "line");
      const std::string name =
          trimmed(line.substr(line.find('=') + 1, line.find(',') - line.find('=') - 1));
      if (!name.empty()) context = "object '" + name + "'";
    } else if (line.rfind("Error=", 0) == 0) {
      line_number = numberAfter(line, "Line number");
      const std::string name = line.substr(6, line.find(' ') - 6);
      if (name == "XML_ERROR_EMPTY_DOCUMENT") {
        problem = "empty file, expected an MJCF <mujoco> document";
      } else {
        problem = "not well-formed XML (" + name + ")";
      }
    } else if (line.rfind("XML parse error", 0) == 0) {
      continue;  // TinyXML's header; its details follow on the next line
    } else {
      if (line.rfind("XML Error: ", 0) == 0) line = line.substr(11);
      if (line.rfind("Error: ", 0) == 0) line = line.substr(7);
      problem += (problem.empty() ? "" : "; ") + line;
    }
  }
  if (problem.empty()) problem = "cannot load it";
  std::string out = file;
  if (line_number > 0) out += ":" + std::to_string(line_number);
  out += ": MJCF: " + problem;
  // The element or object, unless the problem already names it.
  if (!context.empty() &&
      problem.find(context.substr(context.find(' ') + 1)) == std::string::npos) {
    out += " (" + context + ")";
  }
  return out;
}

bool isNonFiniteNumber(const std::string& token) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && !std::isfinite(v);
}

struct XmlSpot {
  int line = 0;      // 0: not found
  std::string text;  // the element and attribute, as <geom size="nan 1 1">
};

// The first attribute of `xml` holding a number that is not finite ("nan", "inf"). A lexical
// scan: it only says where; the model check says whether.
XmlSpot findNonFiniteAttribute(const std::string& xml) {
  int line = 1;
  std::string element;
  for (size_t i = 0; i < xml.size(); ++i) {
    const char c = xml[i];
    if (c == '\n') {
      ++line;
    } else if (c == '<' && i + 1 < xml.size() &&
               std::isalpha(static_cast<unsigned char>(xml[i + 1]))) {
      size_t j = i + 1;
      while (j < xml.size() && (std::isalnum(static_cast<unsigned char>(xml[j])) || xml[j] == '_'))
        ++j;
      element = xml.substr(i + 1, j - i - 1);
    } else if ((c == '"' || c == '\'') && i > 0) {
      // An attribute value: name="..." (the name is the word before '=').
      size_t k = i;
      while (k > 0 && std::isspace(static_cast<unsigned char>(xml[k - 1]))) --k;
      if (k == 0 || xml[k - 1] != '=') continue;
      --k;
      while (k > 0 && std::isspace(static_cast<unsigned char>(xml[k - 1]))) --k;
      const size_t name_end = k;
      while (k > 0 && (std::isalnum(static_cast<unsigned char>(xml[k - 1])) || xml[k - 1] == '_'))
        --k;
      const std::string attribute = xml.substr(k, name_end - k);
      const size_t close = xml.find(c, i + 1);
      if (close == std::string::npos) break;
      const std::string value = xml.substr(i + 1, close - i - 1);
      const bool is_name = attribute == "name" || attribute == "class" || attribute == "childclass";
      std::istringstream tokens(value);
      for (std::string token; !is_name && tokens >> token;) {
        if (isNonFiniteNumber(token)) {
          return {line, "<" + element + " " + attribute + "=\"" + value + "\">"};
        }
      }
      for (size_t n = i + 1; n < close; ++n) line += xml[n] == '\n';
      i = close;
    }
  }
  return {};
}

// The first number of the model that is not finite, as "geom 'w' size"; empty when all are.
std::string findNonFiniteValue(const mjModel* m) {
  struct Field {
    mjtObj type;
    const char* kind;
    const char* what;
    const mjtNum* values;
    int count;
    int per_object;
  };
  const Field fields[] = {
      {mjOBJ_GEOM, "geom", "size", m->geom_size, m->ngeom, 3},
      {mjOBJ_GEOM, "geom", "pos", m->geom_pos, m->ngeom, 3},
      {mjOBJ_GEOM, "geom", "orientation", m->geom_quat, m->ngeom, 4},
      {mjOBJ_GEOM, "geom", "friction", m->geom_friction, m->ngeom, 3},
      {mjOBJ_BODY, "body", "pos", m->body_pos, m->nbody, 3},
      {mjOBJ_BODY, "body", "orientation", m->body_quat, m->nbody, 4},
      {mjOBJ_BODY, "body", "mass", m->body_mass, m->nbody, 1},
      {mjOBJ_BODY, "body", "inertia", m->body_inertia, m->nbody, 3},
      {mjOBJ_BODY, "body", "centre of mass", m->body_ipos, m->nbody, 3},
      {mjOBJ_JOINT, "joint", "pos", m->jnt_pos, m->njnt, 3},
      {mjOBJ_JOINT, "joint", "axis", m->jnt_axis, m->njnt, 3},
      {mjOBJ_JOINT, "joint", "range", m->jnt_range, m->njnt, 2},
      {mjOBJ_SITE, "site", "pos", m->site_pos, m->nsite, 3},
      {mjOBJ_SITE, "site", "orientation", m->site_quat, m->nsite, 4},
      {mjOBJ_ACTUATOR, "actuator", "gear", m->actuator_gear, m->nu, 6},
      {mjOBJ_ACTUATOR, "actuator", "ctrlrange", m->actuator_ctrlrange, m->nu, 2},
      {mjOBJ_ACTUATOR, "actuator", "gain", m->actuator_gainprm, m->nu, mjNGAIN},
  };
  for (const Field& f : fields) {
    for (int i = 0; i < f.count * f.per_object; ++i) {
      if (std::isfinite(f.values[i])) continue;
      const int id = i / f.per_object;
      const char* name = mj_id2name(m, f.type, id);
      return std::string(f.kind) + " " +
             (name != nullptr && name[0] != '\0' ? "'" + std::string(name) + "'"
                                                 : "#" + std::to_string(id) + " (unnamed)") +
             " " + f.what;
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(m->qpos0[i]))
      return "initial joint position qpos0[" + std::to_string(i) + "]";
  }
  return "";
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// MuJoCo loads NaN and inf as they are (NaN with only a warning); a model holding one would
// fail much later as "unstable physics" or as rays that hit nothing. `source` names the input
// in the message; `xml` is its text, to point at the line.
void rejectNonFinite(const mjModel* m, const std::string& source, const std::string& xml) {
  bool nan_warning = false;
  for (const std::string& w : t_warnings)
    nan_warning = nan_warning || w.find("NaN") != std::string::npos;
  t_warnings.clear();
  const std::string value = findNonFiniteValue(m);
  if (value.empty() && !nan_warning) return;
  const XmlSpot spot = findNonFiniteAttribute(xml);
  std::string message =
      source + (spot.line > 0 ? ":" + std::to_string(spot.line) : "") + ": MJCF: ";
  if (value.empty()) {
    message += (spot.line > 0 ? spot.text + ": " : "") + "not a finite number";
  } else {
    message += value + " is not a finite number";
    if (spot.line > 0) message += " (" + spot.text + ")";
  }
  throw SimError(message);
}

}  // namespace

MujocoModel::MujocoModel(mjModel* model) : model_(model), data_(mj_makeData(model)) {
  if (!data_) throw SimError("MuJoCo: cannot allocate mjData");
  reset();
}

MujocoModel MujocoModel::fromXmlString(const std::string& xml, const std::string& source) {
  installMujocoHooks();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, kVirtualName, static_cast<int>(xml.size())) != 0) {
    throw SimError("MuJoCo: cannot allocate the virtual scene file");
  }
  const int index = mj_findFileVFS(&vfs, kVirtualName);
  std::memcpy(vfs.filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  const LoadWarnings warnings;
  mjModel* model = mj_loadXML(kVirtualName, &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (model == nullptr) throw SimError(describeLoadError(source, error));
  std::unique_ptr<mjModel, ModelDeleter> owned(model);
  rejectNonFinite(model, source, xml);
  return MujocoModel(owned.release());
}

MujocoModel MujocoModel::fromFile(const std::string& path) {
  installMujocoHooks();
  char error[1024] = "";
  const LoadWarnings warnings;
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (model == nullptr) throw SimError(describeLoadError(path, error));
  std::unique_ptr<mjModel, ModelDeleter> owned(model);
  rejectNonFinite(model, path, fileText(path));
  return MujocoModel(owned.release());
}

void MujocoModel::reset() {
  mj_resetData(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

}  // namespace slamsim::sim

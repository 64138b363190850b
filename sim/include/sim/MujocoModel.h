#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace slamsim::sim {

// A model that failed to load or a simulation that cannot go on; the message says why.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one mjModel and its mjData; both are freed together.
class MujocoModel {
 public:
  // Compiles MJCF text held in memory. `<include file>` inside it must use absolute paths.
  // `source` names the text in error messages.
  static MujocoModel fromXmlString(const std::string& xml, const std::string& source = "MJCF text");
  // Errors are one line, "PATH:LINE: MJCF: problem"; models holding a NaN or an infinity are
  // rejected too (MuJoCo would load them).
  static MujocoModel fromFile(const std::string& path);

  mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_.get(); }
  // Back to qpos0 / zero velocity, then forward kinematics, so poses are valid at once.
  void reset();

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  explicit MujocoModel(mjModel* model);

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
};

}  // namespace slamsim::sim

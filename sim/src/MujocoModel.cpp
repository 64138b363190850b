#include "sim/MujocoModel.h"

#include <cstring>

#include "sim/MujocoAllocator.h"

namespace slamsim::sim {
namespace {

constexpr char kVirtualName[] = "slamsim_scene.xml";

}  // namespace

MujocoModel::MujocoModel(mjModel* model) : model_(model), data_(mj_makeData(model)) {
  if (!data_) throw SimError("MuJoCo: cannot allocate mjData");
  reset();
}

MujocoModel MujocoModel::fromXmlString(const std::string& xml) {
  installMujocoAllocator();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, kVirtualName, static_cast<int>(xml.size())) != 0) {
    throw SimError("MuJoCo: cannot allocate the virtual scene file");
  }
  const int index = mj_findFileVFS(&vfs, kVirtualName);
  std::memcpy(vfs.filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(kVirtualName, &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (model == nullptr) throw SimError(std::string("MuJoCo cannot load the scene: ") + error);
  return MujocoModel(model);
}

MujocoModel MujocoModel::fromFile(const std::string& path) {
  installMujocoAllocator();
  char error[1024] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (model == nullptr) throw SimError(path + ": MuJoCo cannot load it: " + error);
  return MujocoModel(model);
}

void MujocoModel::reset() {
  mj_resetData(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

}  // namespace slamsim::sim

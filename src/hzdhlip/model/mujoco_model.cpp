#include "hzdhlip/model/mujoco_model.hpp"

#include <array>
#include <cstring>
#include <fstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {

MjModelPtr loadMujocoModel(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw InputError(file.string() + ": model file does not exist");
  }
  std::array<char, 1024> err{};
  mjModel* m = nullptr;
  if (file.extension() == ".mjb") {
    m = mj_loadModel(file.c_str(), nullptr);
    if (!m) throw InputError(file.string() + ": MuJoCo: cannot load binary model");
  } else {
    m = mj_loadXML(file.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
    if (!m) throw InputError(file.string() + ": MuJoCo: " + std::string(err.data()));
  }
  return MjModelPtr(m);
}

MjModelPtr loadMujocoModelFromString(const std::string& xml, const std::string& name) {
  // MuJoCo 2.2 loads XML from a virtual file system.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string vname = "model.xml";
  if (mj_makeEmptyFileVFS(&vfs, vname.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(name + ": cannot create a virtual file for the model");
  }
  const int idx = mj_findFileVFS(&vfs, vname.c_str());
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(vname.c_str(), &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  if (!m) throw InputError(name + ": MuJoCo: " + std::string(err.data()));
  return MjModelPtr(m);
}

MjDataPtr makeData(const mjModel* m) { return MjDataPtr(mj_makeData(m)); }

std::filesystem::path defaultModelPath() { return dataDir() / "models" / "adam" / "scene.xml"; }

}  // namespace hzdhlip

#include "sim/mujoco_model.hpp"

#include <array>
#include <cstring>
#include <filesystem>

namespace tov {

MjModelPtr loadModel(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path + ": model file not found");
  std::array<char, 1024> error{};
  MjModelPtr model(mj_loadXML(path.c_str(), nullptr, error.data(), error.size()));
  if (!model) throw ModelError(path + ": " + error.data());
  return model;
}

MjModelPtr loadModelFromString(const std::string& xml) {
  // An in-memory virtual file system (2 MB struct: on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "inline_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw ModelError("inline model: cannot create the virtual file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, 1024> error{};
  MjModelPtr model(mj_loadXML(name, vfs.get(), error.data(), error.size()));
  mj_deleteVFS(vfs.get());
  if (!model) throw ModelError(std::string("inline model: ") + error.data());
  return model;
}

MjDataPtr makeData(const mjModel* model) { return MjDataPtr(mj_makeData(model)); }

int requireId(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) {
    throw ModelError(std::string("model has no ") + mju_type2Str(type) + " named '" + name + "'");
  }
  return id;
}

}  // namespace tov

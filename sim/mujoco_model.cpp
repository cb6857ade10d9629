#include "sim/mujoco_model.hpp"

#include <array>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/one_line.hpp"

namespace tov {

namespace {

/// MuJoCo 2.2's C code is built with unwind tables (the default on x86-64), so the exception
/// crosses its frames back to the trial that called it.
void throwMujocoError(const char* message) { throw MujocoError(std::string("MuJoCo error: ") + message); }

void hookMujocoErrors() {
  static const bool hooked = [] {
    mju_user_error = throwMujocoError;
    return true;
  }();
  (void)hooked;
}

}  // namespace

MjModelPtr loadModel(const std::string& path) {
  hookMujocoErrors();
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path + ": model file not found");
  std::array<char, 1024> error{};
  MjModelPtr model(mj_loadXML(path.c_str(), nullptr, error.data(), error.size()));
  if (!model) throw ModelError(path + ": " + oneLine(error.data()));
  return model;
}

MjModelPtr loadModelFromString(const std::string& xml, const std::string& file_name, const std::string& label) {
  hookMujocoErrors();
  // An in-memory virtual file system (2 MB struct: on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = file_name.c_str();
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw ModelError(label + ": cannot create the virtual file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, 1024> error{};
  MjModelPtr model(mj_loadXML(name, vfs.get(), error.data(), error.size()));
  mj_deleteVFS(vfs.get());
  if (!model) throw ModelError(label + ": " + oneLine(error.data()));
  return model;
}

MjDataPtr makeData(const mjModel* model) {
  hookMujocoErrors();
  MjDataPtr data(mj_makeData(model));
  if (!data) throw MujocoError("MuJoCo error: cannot allocate an mjData");
  return data;
}

int requireId(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) {
    throw ModelError(std::string("model has no ") + mju_type2Str(type) + " named '" + name + "'");
  }
  return id;
}

}  // namespace tov

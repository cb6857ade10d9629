// Owning handles for MuJoCo models and data, and loading with one clear error.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace tov {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// A model file or MuJoCo error, with the file name in the message.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A MuJoCo error at run time (mju_error: an exhausted mjData stack, a failed allocation, ...).
/// MuJoCo would print it and exit the process; once a model or data has been made here, its
/// error callback throws this instead, so that the error fails the one trial it happens in.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads an MJCF file. Throws ModelError with MuJoCo's message on failure.
MjModelPtr loadModel(const std::string& path);
/// Loads an MJCF model from a string (tests keep their models inline), as the virtual file
/// `file_name`: its folder, if any, is where MuJoCo resolves the model's includes. `label` names
/// the model in the ModelError it throws.
MjModelPtr loadModelFromString(const std::string& xml, const std::string& file_name = "inline_model.xml",
                               const std::string& label = "inline model");
/// A fresh mjData for the model (one per thread over a shared model). After a MujocoError the
/// data's stack is not unwound: reset it (mj_resetData) before using it again.
MjDataPtr makeData(const mjModel* model);

/// Id of a named object; throws ModelError naming the kind and name if it does not exist.
int requireId(const mjModel* model, mjtObj type, const std::string& name);

}  // namespace tov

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

/// Loads an MJCF file. Throws ModelError with MuJoCo's message on failure.
MjModelPtr loadModel(const std::string& path);
/// Loads an MJCF model from a string (tests keep their models inline).
MjModelPtr loadModelFromString(const std::string& xml);
/// A fresh mjData for the model (one per thread over a shared model).
MjDataPtr makeData(const mjModel* model);

/// Id of a named object; throws ModelError naming the kind and name if it does not exist.
int requireId(const mjModel* model, mjtObj type, const std::string& name);

}  // namespace tov

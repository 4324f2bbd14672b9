// Loading MuJoCo models, with ownership and clear errors.
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>

namespace hzdhlip {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads an MJCF (or MJB) file. Throws InputError "FILE: MuJoCo: <message>" (one line) when
// the file is missing, not a regular file or malformed, and "FILE: the model has no body with
// mass" for a model without a robot (`<mujoco/>`). Installs the MuJoCo message handlers
// (mujoco_messages.hpp) unless a warning handler is already set.
MjModelPtr loadMujocoModel(const std::filesystem::path& file);

// Loads a model from MJCF text (tests, generated scenes). `name` is used in errors.
MjModelPtr loadMujocoModelFromString(const std::string& xml, const std::string& name = "<string>");

MjDataPtr makeData(const mjModel* m);

// The bundled ADAM robot standing on a flat floor.
std::filesystem::path defaultModelPath();

}  // namespace hzdhlip

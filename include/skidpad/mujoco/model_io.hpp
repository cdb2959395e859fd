#pragma once
// Owning handles for MuJoCo's model and data, and loading an MJCF file.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace skidpad {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Where skidpad's own data (models/, scenarios/) may live, best first; only directories
// holding models/: $SKIDPAD_DATA_DIR; <prefix>/share/skidpad for a binary in <prefix>/bin
// (installed skidpad and programs installed beside it); then for a binary in the build tree
// (this library linked into a program or the Python module under it) the source tree and
// the configured install prefix's share/skidpad, else these two the other way round.
std::vector<std::filesystem::path> data_dirs();

// A relative data path ("models/unicycle.xml", "scenarios/paper-circle.toml"): from the
// working directory if the file is there, else from the first of data_dirs() holding it,
// else as given. An absolute path comes back as it is.
std::filesystem::path resolve_data_path(const std::filesystem::path& path);

// `model` as MujocoConfig::model names it, resolved by resolve_data_path.
std::filesystem::path resolve_model_path(const std::string& model);

// Compiles the MJCF file. Throws std::invalid_argument("mujoco.model: <file>: <MuJoCo's
// message>") when MuJoCo cannot load it.
ModelPtr load_model(const std::filesystem::path& file);

DataPtr make_data(const mjModel* m);

}  // namespace skidpad

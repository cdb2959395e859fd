#pragma once
// Owning handles for MuJoCo's model and data, loading an MJCF file, and MuJoCo's error
// and warning handlers.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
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

// A fatal MuJoCo error (mju_error: a stack or buffer overflow, an allocation failure, a
// model MuJoCo cannot simulate), thrown from MuJoCo's error handler with its message.
struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Installs, once per process, MuJoCo's handlers: errors throw MujocoError; warnings go to
// the innermost WarningCapture of the thread, or else to stderr as one line each
// ("skidpad: mujoco warning: <message>"), never to MuJoCo's MUJOCO_LOG.TXT. load_model
// calls it.
void install_mujoco_handlers();

// Collects the MuJoCo warnings raised on this thread while it lives.
class WarningCapture {
 public:
  WarningCapture();
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  const std::vector<std::string>& messages() const { return messages_; }
  // Prints the collected messages as the handler would without a capture, and forgets them.
  void report();

 private:
  friend void on_mujoco_warning(const char* message);
  std::vector<std::string> messages_;
  WarningCapture* outer_;
};

// MuJoCo's words on one line, without its "WARNING: " or trailing blanks.
std::string one_line(const std::string& message);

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

// `model` as MujocoConfig::model names it, resolved by resolve_data_path (the scenario
// loader makes the paths in scenario files absolute, from the scenario's directory).
std::filesystem::path resolve_model_path(const std::string& model);

// The compiled MJCF file: compiled once a process (per path and text of the file) and
// copied on every later call (a copy is
// the same model, bit for bit), so that a sweep's workers, forked from the process that
// planned it, copy the model instead of parsing and compiling it again. Throws
// std::invalid_argument("mujoco.model: <file>: <MuJoCo's message>") when MuJoCo cannot load
// it. Thread-safe.
ModelPtr load_model(const std::filesystem::path& file);

// Throws std::invalid_argument("mujoco.model: <file>: <MuJoCo's message>") when MuJoCo
// cannot make the data (MujocoError, e.g. a memory size it cannot allocate).
DataPtr make_data(const mjModel* m, const std::string& file = "the model");

}  // namespace skidpad

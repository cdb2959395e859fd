#include "skidpad/mujoco/model_io.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace skidpad {
namespace {

thread_local WarningCapture* capture = nullptr;  // innermost on this thread

[[noreturn]] void on_mujoco_error(const char* message) {
  throw MujocoError("MuJoCo error: " + one_line(message));
}

}  // namespace

void on_mujoco_warning(const char* message) {
  if (capture)
    capture->messages_.push_back(one_line(message));
  else
    std::cerr << "skidpad: mujoco warning: " << one_line(message) << "\n";
}

std::string one_line(const std::string& message) {
  std::string s = message;
  std::replace(s.begin(), s.end(), '\n', ' ');
  if (s.rfind("WARNING: ", 0) == 0) s.erase(0, 9);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
}

WarningCapture::WarningCapture() : outer_(capture) { capture = this; }
WarningCapture::~WarningCapture() { capture = outer_; }

void WarningCapture::report() {
  for (const std::string& m : messages_) std::cerr << "skidpad: mujoco warning: " << m << "\n";
  messages_.clear();
}

namespace {

// The file of the binary holding this code: the executable, or the shared object (the
// Python module) it was linked into.
std::filesystem::path this_binary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_binary), &info) && info.dli_fname &&
      std::string_view(info.dli_fname).find(".so") != std::string_view::npos)
    return info.dli_fname;
  return "/proc/self/exe";
}

std::filesystem::path real_path(const std::filesystem::path& p) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(p, ec);
  return ec ? p : c;
}

}  // namespace

std::vector<std::filesystem::path> data_dirs() {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SKIDPAD_DATA_DIR"); env && *env) dirs.emplace_back(env);
  const fs::path binary = real_path(this_binary());
  dirs.push_back(binary.parent_path().parent_path() / "share" / "skidpad");  // <prefix>/bin/x
  const fs::path rel = binary.lexically_relative(real_path(SKIDPAD_BINARY_DIR));
  const bool in_build = !rel.empty() && *rel.begin() != "..";
  dirs.emplace_back(in_build ? SKIDPAD_SOURCE_DIR : SKIDPAD_INSTALL_DATADIR);
  dirs.emplace_back(in_build ? SKIDPAD_INSTALL_DATADIR : SKIDPAD_SOURCE_DIR);
  std::error_code ec;
  std::erase_if(dirs, [&](const fs::path& d) { return !fs::is_directory(d / "models", ec); });
  return dirs;
}

std::filesystem::path resolve_data_path(const std::filesystem::path& path) {
  if (path.is_absolute() || std::filesystem::exists(path)) return path;
  for (const auto& dir : data_dirs())
    if (std::filesystem::exists(dir / path)) return dir / path;
  return path;
}

std::filesystem::path resolve_model_path(const std::string& model) {
  return resolve_data_path(model);
}

ModelPtr load_model(const std::filesystem::path& file) {
  install_mujoco_handlers();
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, ModelPtr> compiled;  // by path and text
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::pair<std::string, std::string> key{file.string(), text.str()};
  const std::lock_guard lock(mutex);
  if (const auto it = compiled.find(key); it != compiled.end())
    return ModelPtr(mj_copyModel(nullptr, it->second.get()));
  char error[1000] = "";
  ModelPtr m;
  try {
    m.reset(mj_loadXML(file.c_str(), nullptr, error, sizeof error));
  } catch (const MujocoError& e) {
    throw std::invalid_argument("mujoco.model: " + file.string() + ": " + e.what());
  }
  if (!m) throw std::invalid_argument("mujoco.model: " + file.string() + ": " + one_line(error));
  ModelPtr copy(mj_copyModel(nullptr, m.get()));
  compiled.emplace(key, std::move(m));
  return copy;
}

DataPtr make_data(const mjModel* m, const std::string& file) {
  try {
    DataPtr d(mj_makeData(m));
    if (!d) throw MujocoError("cannot allocate mjData");
    return d;
  } catch (const MujocoError& e) {
    throw std::invalid_argument("mujoco.model: " + file + ": " + e.what());
  }
}

}  // namespace skidpad

// Where relative data paths (models/, scenarios/) resolve: the working directory, then
// $SKIDPAD_DATA_DIR, then (for this test, a binary in the build tree) the source tree.
#include "skidpad/mujoco/model_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace skidpad {
namespace {

namespace fs = std::filesystem;

TEST(ModelIo, BuildTreeBinariesReadTheSourceTree) {
  ::unsetenv("SKIDPAD_DATA_DIR");
  const auto dirs = data_dirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(fs::weakly_canonical(dirs.front()), fs::weakly_canonical(SKIDPAD_SOURCE_DIR));
  EXPECT_EQ(resolve_model_path("models/unicycle.xml"),
            fs::path(dirs.front()) / "models/unicycle.xml");
  EXPECT_EQ(resolve_data_path("no/such.toml"), fs::path("no/such.toml"));
  EXPECT_EQ(resolve_data_path("/abs/x.xml"), fs::path("/abs/x.xml"));
}

TEST(ModelIo, DataDirFromTheEnvironmentComesFirst) {
  const fs::path dir = fs::temp_directory_path() / ("skidpad_data_" + std::to_string(::getpid()));
  fs::create_directories(dir / "models");
  std::ofstream(dir / "models/unicycle.xml") << "<mujoco/>\n";
  ::setenv("SKIDPAD_DATA_DIR", dir.c_str(), 1);
  EXPECT_EQ(data_dirs().front(), dir);
  EXPECT_EQ(resolve_model_path("models/unicycle.xml"), dir / "models/unicycle.xml");
  ::unsetenv("SKIDPAD_DATA_DIR");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skidpad

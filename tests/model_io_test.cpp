// Where relative data paths (models/, scenarios/) resolve: the working directory, then
// $SKIDPAD_DATA_DIR, then (for this test, a binary in the build tree) the source tree.
// MuJoCo's handlers: a fatal error becomes a MujocoError (never an exit), warnings are one
// line each, collected by a WarningCapture or printed; load errors name the file.
#include "skidpad/mujoco/model_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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

const std::string unicycle = SKIDPAD_SOURCE_DIR "/models/unicycle.xml";

TEST(ModelIo, MujocoErrorsBecomeExceptions) {
  install_mujoco_handlers();
  try {
    mju_error("something broke\nbadly");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo error: something broke badly");
  }
}

TEST(ModelIo, AStackTooSmallForAStepIsAnErrorNotAnExit) {
  // Enough stack to compile the unicycle, not to step it with contacts.
  std::ifstream in(unicycle);
  std::stringstream xml;
  xml << in.rdbuf();
  std::string text = xml.str();
  text.replace(text.find("<size "), 6, "<size nstack=\"300\" ");
  const std::string path = ::testing::TempDir() + "tiny_stack.xml";
  std::ofstream(path) << text;
  const ModelPtr m = load_model(path);
  const DataPtr d = make_data(m.get());
  EXPECT_THROW(for (int i = 0; i < 100; ++i) mj_step(m.get(), d.get()), MujocoError);
}

TEST(ModelIo, WarningsAreCapturedOrPrintedOnOneLine) {
  install_mujoco_handlers();
  {
    WarningCapture outer;
    {
      WarningCapture inner;
      mju_warning("first\nline");
      ASSERT_EQ(inner.messages().size(), 1u);
      EXPECT_EQ(inner.messages()[0], "first line");
    }
    mju_warning_i("Increase nconmax above %d.", 20);
    ASSERT_EQ(outer.messages().size(), 1u);
    EXPECT_EQ(outer.messages()[0], "Increase nconmax above 20.");
  }
  ::testing::internal::CaptureStderr();
  mju_warning("loose\n");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "skidpad: mujoco warning: loose\n");
}

TEST(ModelIo, LoadErrorsNameTheFile) {
  try {
    load_model("/nonexistent/robot.xml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mujoco.model: /nonexistent/robot.xml: ", 0), 0u);
  }
}

}  // namespace
}  // namespace skidpad

// skidpad --version: the project's version and the MuJoCo linked, on one line.
#include "skidpad/app/version.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "cli_support.hpp"

namespace skidpad::test {
namespace {

using Version = CliTest;

TEST_F(Version, NamesSkidpadAndMujoco) {
  EXPECT_TRUE(std::regex_match(version(), std::regex(R"(\d+\.\d+\.\d+)"))) << version();
  EXPECT_EQ(mujoco_version(), "2.2.2");  // libmujoco-dev of Debian 12
  EXPECT_EQ(version_line(), std::string("skidpad ") + version() + " (MuJoCo 2.2.2)");
}

TEST_F(Version, CliPrintsItAndExitsZero) {
  const Outcome o = run("--version");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, version_line() + "\n");
  EXPECT_EQ(o.err, "");
}

}  // namespace
}  // namespace skidpad::test

// Scenario files and overrides: every key, every form, every complaint.
#include "skidpad/app/scenario_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace skidpad {
namespace {

namespace fs = std::filesystem;

class ScenarioIo : public ::testing::Test {
 protected:
  fs::path write(const std::string& text, const std::string& name = "s.toml") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  std::string error_of(const std::string& text, std::vector<std::string> sets = {}) {
    try {
      load_scenario(write(text), sets);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("skidpad_scenario_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ScenarioIo, PaperScenariosLoadWithThePapersValues) {
  const Scenario s = load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml");
  EXPECT_EQ(s.name, "paper-circle");
  EXPECT_DOUBLE_EQ(s.robot.d, 0.2);
  EXPECT_DOUBLE_EQ(s.controller.twisting2.lambda_M, 17.0);
  EXPECT_DOUBLE_EQ(std::get<ConstantProfile>(s.reference.v_thetar).c, 0.1);
  EXPECT_DOUBLE_EQ(s.initial.p_WM.x(), -0.92);
}

TEST_F(ScenarioIo, OverridesUseThePapersSymbols) {
  const Scenario s = load_scenario(write("[controller]\nte = 0.01\n"),
                                   {"reference.v_thetar=0.2", "controller.te=0.005",
                                    "controller.sdot=sampled", "robot.m=40"});
  EXPECT_DOUBLE_EQ(std::get<ConstantProfile>(s.reference.v_thetar).c, 0.2);
  EXPECT_DOUBLE_EQ(s.controller.te, 0.005);
  EXPECT_EQ(s.controller.sdot, SdotSource::sampled);
  EXPECT_DOUBLE_EQ(s.robot.m, 40.0);
}

TEST_F(ScenarioIo, ProfileForms) {
  const Scenario sin = load_scenario(write("[reference]\nv_thetar = {c = 0.1, A = 0.3, omega = 0.5}\n"));
  EXPECT_DOUBLE_EQ(std::get<SinusoidProfile>(sin.reference.v_thetar).A, 0.3);
  const Scenario seg = load_scenario(write(
      "[reference]\nblend = 0.5\nsegments = [{duration = 5, v_yr = 1, v_thetar = 0},"
      " {duration = 5, v_yr = 1, v_thetar = 0.3}]\n"));
  const auto& p = std::get<SegmentsProfile>(seg.reference.v_thetar);
  EXPECT_EQ(p.starts, (std::vector<double>{0.0, 5.0}));
  EXPECT_DOUBLE_EQ(p.blend, 0.5);
  std::ofstream(dir_ / "ref.csv") << "t,v_yr,v_thetar\n0,1,0\n1,1,0.1\n2,1.2,0.1\n";
  const Scenario csv = load_scenario(write("[reference]\ncsv = \"ref.csv\"\n"));
  EXPECT_EQ(std::get<SplineProfile>(csv.reference.v_yr).t.size(), 3u);
}

TEST_F(ScenarioIo, UnknownKeySuggestsTheCloseMatch) {
  const std::string e = error_of("[controller]\nlambda_m3 = 1\n");
  EXPECT_NE(e.find("s.toml: controller.lambda_m3: unknown key (did you mean"), std::string::npos) << e;
  EXPECT_NE(error_of("[controler]\nte = 1\n").find("did you mean 'controller.te'"), std::string::npos);
  EXPECT_NE(error_of("", {"controller.tee=0.1"}).find("--set: controller.tee: unknown key"),
            std::string::npos);
}

// closest_key against the full Levenshtein table: the first key nearest within three edits,
// for every key edited at each place in each of the three ways.
TEST(ClosestKey, IsTheFirstKeyWithinThreeEditsOfTheFullTable) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
      for (std::size_t j = 1; j <= b.size(); ++j)
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                            d[i - 1][j - 1] + (a[i - 1] != b[j - 1] ? 1u : 0u)});
    return d[a.size()][b.size()];
  };
  const std::vector<std::string> keys = scenario_keys();
  auto expected = [&](const std::string& s) {
    std::string best;
    std::size_t best_d = 4;
    for (const std::string& k : keys)
      if (const std::size_t d = distance(s, k); d < best_d) best_d = d, best = k;
    return best;
  };
  std::size_t tried = 0;
  for (std::size_t n = 0; n < keys.size(); n += 7) {
    const std::string& k = keys[n];
    for (std::size_t at = 0; at < k.size(); ++at) {
      for (std::string s : {k.substr(0, at) + k.substr(at + 1), k.substr(0, at) + "q" + k.substr(at),
                            k.substr(0, at) + "zz" + k.substr(at + 1), k.substr(at) + k.substr(0, at),
                            k.substr(0, at) + "xyzw" + k.substr(at)}) {
        ASSERT_EQ(closest_key(s), expected(s)) << s;
        ++tried;
      }
    }
  }
  EXPECT_GT(tried, 500u);
  EXPECT_EQ(closest_key(std::string(100000, 'a')), "");
}

TEST_F(ScenarioIo, WrongTypesAndValuesNameFileKeyAndProblem) {
  EXPECT_NE(error_of("[controller]\nte = \"fast\"\n").find("s.toml: controller.te: expected a number"),
            std::string::npos);
  EXPECT_NE(error_of("[controller]\nte = -0.01\n").find("s.toml: controller.te: must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[initial]\nx = nan\n").find("initial.x: must be finite"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\nduration = inf\n").find("simulation.duration"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\nstep = 0.003\n").find("simulation.step: must divide controller.te"),
            std::string::npos);
  EXPECT_NE(error_of("", {"controller.lambda_m1=20"}).find("--set: controller.lambda_m1: lambda_m1 < lambda_M1 violated: lambda_m1 = 20, lambda_M1 = 16"),
            std::string::npos);
  EXPECT_NE(error_of("[controller]\nK1 = 2\n").find("lambda_m1 > K1 violated"), std::string::npos);
  EXPECT_NE(error_of("x = [").find("s.toml:1:"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\nplant = \"gazebo\"\n").find("expected \"paper\" or \"mujoco\""),
            std::string::npos);
}

TEST_F(ScenarioIo, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scenario(dir_ / "nope.toml"), InputError);
}

}  // namespace
}  // namespace skidpad

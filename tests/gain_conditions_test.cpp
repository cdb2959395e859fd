// Issue 6, test 5: every controller's gain conditions, violated on the real binary's command
// line, give exit 2 and one line naming a scenario key and the inequality; nothing runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

struct Violation {
  const char* controller;
  const char* sets;        // the overrides that break it, each after --set
  const char* key;         // the key the message names
  const char* inequality;  // and the inequality
};

// The paper circle's gains, and the other laws' defaults, broken one condition at a time.
const Violation violations[] = {
    {"twisting", "controller.lambda_M1=0.5", "controller.lambda_m1", "lambda_m1 < lambda_M1"},
    {"twisting", "controller.K1=0.8 --set controller.lambda_M1=2", "controller.lambda_M1",
     "lambda_M1 > lambda_m1 + 2 K1"},
    {"twisting-implicit", "controller.K2=3", "controller.lambda_m2", "lambda_m2 > K2"},
    {"qc3", "controller.qc3.L=15", "controller.qc3.L", "L >= alpha + C"},
    {"qc3", "controller.qc3.C=45", "controller.qc3.alpha", "alpha > C"},
    {"qc3", "controller.qc3.L=[80,12]", "controller.qc3[2].L", "L >= alpha + C"},
    {"super-twisting", "controller.super_twisting.k2=3", "controller.super_twisting.k2", "k2 > L"},
    {"super-twisting", "controller.super_twisting.k1=2", "controller.super_twisting.k1",
     "k1^2 >= 4 L (k2 + L) / (k2 - L)"},
    {"smc1", "controller.smc1.phi=0.01", "controller.smc1.phi", "te k / phi < 2"},
    {"smc1", "controller.smc1.K=6", "controller.smc1.k", "k > K"},
    {"kanayama", "controller.kanayama.Ky=-1", "controller.kanayama.Ky", "Ky > 0"},
    {"cascade", "controller.cascade.Ky=-1", "controller.cascade.Ky", "Ky > 0"},
    {"cascade", "controller.cascade.lambda_M=[16,0.5]", "controller.cascade[2].lambda_M",
     "0 < lambda_m < lambda_M"},
    {"cascade", "controller.cascade.inner=qc3 --set controller.qc3.L=15", "controller.qc3.L",
     "L >= alpha + C"},
    {"cascade", "simulation.plant=mujoco --set mujoco.traction.phi=0.001", "mujoco.traction.phi",
     "dt k / phi < 2"},
};

class GainConditions : public test::CliTest {};

TEST_F(GainConditions, EachViolationIsOneLineNamingTheKeyAndTheInequality) {
  const std::vector<std::string> keys = scenario_keys();
  for (const Violation& v : violations) {
    SCOPED_TRACE(std::string(v.controller) + " " + v.sets);
    expect_bad_input("run " + test::scenario_path("paper-circle") + " --controller " +
                         v.controller + " --set " + v.sets,
                     {std::string(v.key) + ": " + v.inequality + " violated"});
    // The key named is one a scenario accepts (less the channel marker "[2]").
    std::string key = v.key;
    if (const auto b = key.find("[2]"); b != std::string::npos) key.erase(b, 3);
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

TEST_F(GainConditions, TheOtherLawsGainsAreNotCheckedForTheChosenOne) {
  // A broken qc3 gain does not stop a twisting run: only the chosen law is validated.
  const test::Outcome o = run("run " + test::scenario_path("paper-circle") +
                              " --set controller.qc3.L=1 --set simulation.duration=0.5 --out r");
  EXPECT_EQ(o.status, 0) << o.err;
}

}  // namespace
}  // namespace skidpad

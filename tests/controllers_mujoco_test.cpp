// Issue 6 on the MuJoCo plant: the controllers beyond the paper against its twisting law on
// the paper's circle (test 3: chattering at comparable error; explicit against implicit
// twisting at te = 0.01 and 0.05 s), and Kanayama's non-robust law against the sliding-mode
// laws as friction falls on the tight circle (test 4). Runs through the library:
// load_scenario with overrides, simulate, compute_metrics.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

Metrics run(const char* scenario, const std::string& type, std::vector<std::string> sets) {
  sets.push_back("controller.type=\"" + type + "\"");
  const Scenario s =
      load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/" + scenario + ".toml", sets);
  const RunResult r = simulate(s);
  EXPECT_EQ(r.status, RunStatus::ok) << type << ": " << r.failure;
  return compute_metrics(r, s.metrics, s.controller.te);
}

// The paper's circle on the MuJoCo plant at mu = 0.8: 30 s, errors after 15 s.
Metrics circle(const std::string& type, double te = 0.01, const char* plant = "mujoco") {
  return run("paper-circle", type,
             {std::string("simulation.plant=\"") + plant + "\"", "mujoco.mu=0.8",
              "controller.te=" + std::to_string(te)});
}

double torque_tv(const Metrics& m) { return m.plant.at("torque_tv_rate_Nmps"); }
double torque_tv_settled(const Metrics& m) { return m.plant.at("torque_tv_rate_settled_Nmps"); }

// Test 3. Measured at te = 0.01 s (torque TV over the run / after 15 s [N m/s], RMS position
// error after 15 s [mm]): twisting 109 / 112, 0.426; twisting-implicit 12.4 / 9.6, 0.406;
// qc3 (derivatives = model, alpha 40, L 80) 7.76 / 6.71, 0.386. The goal for qc3, a factor of
// 5 in torque TV, is met: 14.1 over the run, 16.7 after settling.
TEST(ControllersMujoco, ImplicitTwistingAndQc3ChatterLessThanTwistingOnTheCircle) {
  const Metrics twisting = circle("twisting"), implicit = circle("twisting-implicit"),
                qc3 = circle("qc3");
  for (const auto& [name, m] : {std::pair{"twisting", &twisting}, {"twisting-implicit", &implicit},
                                {"qc3", &qc3}})
    std::printf("%-17s torque TV %.4g N m/s (after settling %.4g), HF power after settling "
                "%.3g (N m)^2, RMS error after settling %.3g mm\n",
                name, torque_tv(*m), torque_tv_settled(*m),
                m->plant.at("torque_hf_power_settled_N2m2"), 1e3 * m->position.rms_settled);
  std::printf("qc3: torque TV factor %.3g over the run, %.3g after settling; error ratio %.3g\n",
              torque_tv(twisting) / torque_tv(qc3),
              torque_tv_settled(twisting) / torque_tv_settled(qc3),
              qc3.position.rms_settled / twisting.position.rms_settled);
  EXPECT_LT(torque_tv(implicit), torque_tv(twisting));
  EXPECT_LT(torque_tv_settled(implicit), torque_tv_settled(twisting));
  EXPECT_LE(implicit.position.rms_settled, 1.5 * twisting.position.rms_settled);
  EXPECT_GE(torque_tv(twisting) / torque_tv(qc3), 5.0);
  EXPECT_GE(torque_tv_settled(twisting) / torque_tv_settled(qc3), 5.0);
}

// Issue 6's test 3 asks qc3 for an RMS error after settling within 1.5 times twisting's.
// With s, s' from the model and s'' from a first-order differentiator of s' (the default),
// alpha 40, L 80: 0.386 against 0.426 mm, ratio 0.91. Measured ratios at neighbouring gains
// (alpha:L): 35:70 1.14, 35:80 1.12, 35:90 1.79, 40:70 1.11, 40:90 1.04, 45:70 1.06,
// 45:80 0.98, 45:90 1.13; along L = 2 alpha, 30 to 60: 1.38, 1.14, 0.91, 1.13, 1.39, 1.48;
// the landscape is rough (45:100 2.27, 40:160 2.05), and alpha = 25 loses the robot. At
// te = 0.005 the default gives 0.64; at te = 0.015 and 0.02 it does not hold (3.7, 8.5): |s|
// of a sampled 3-sliding mode grows as te^3. Differentiating s alone (derivatives =
// "differentiator", alpha 20, L 30) gives 1.86.
TEST(ControllersMujoco, Qc3ErrorWithinOneAndAHalfTimesTwistings) {
  const Metrics twisting = circle("twisting"), qc3 = circle("qc3");
  EXPECT_LE(qc3.position.rms_settled, 1.5 * twisting.position.rms_settled);
}

// Test 3, explicit against implicit twisting. Measured RMS position error after 15 s [mm]
// and torque TV [N m/s] (MuJoCo) or TV(w~) of both channels [m/s^4] (paper plant):
//                      te = 0.01            te = 0.05
//   MuJoCo explicit    0.426, 109           9.80, 114
//   MuJoCo implicit    0.406, 12.4          0.307, 12.8
//   paper  explicit    0.503, 2540          6.72, 497
//   paper  implicit    0.483, 9.67          0.415, 7.88
// The explicit law's sampled switching costs it 23 (MuJoCo) and 13 (paper) times its error
// at te = 0.05; the implicit law keeps its accuracy.
TEST(ControllersMujoco, ImplicitTwistingKeepsItsAccuracyAtLargeSamplingPeriods) {
  for (const char* plant : {"mujoco", "paper"}) {
    SCOPED_TRACE(plant);
    std::map<std::string, Metrics> m;
    for (const char* type : {"twisting", "twisting-implicit"})
      for (double te : {0.01, 0.05}) m[type + std::to_string(te)] = circle(type, te, plant);
    const Metrics &e1 = m["twisting" + std::to_string(0.01)],
                  &e5 = m["twisting" + std::to_string(0.05)],
                  &i1 = m["twisting-implicit" + std::to_string(0.01)],
                  &i5 = m["twisting-implicit" + std::to_string(0.05)];
    auto chatter = [&](const Metrics& x) {
      return std::string(plant) == "mujoco" ? torque_tv(x) : x.w1_tv_rate + x.w2_tv_rate;
    };
    std::printf("%s: RMS error after settling [mm], chattering: te = 0.01 explicit %.3g, %.3g; "
                "implicit %.3g, %.3g; te = 0.05 explicit %.3g, %.3g; implicit %.3g, %.3g\n",
                plant, 1e3 * e1.position.rms_settled, chatter(e1), 1e3 * i1.position.rms_settled,
                chatter(i1), 1e3 * e5.position.rms_settled, chatter(e5),
                1e3 * i5.position.rms_settled, chatter(i5));
    EXPECT_GT(e5.position.rms_settled, 5.0 * e1.position.rms_settled);
    EXPECT_LT(i5.position.rms_settled, 1.5 * i1.position.rms_settled);
    EXPECT_LT(10.0 * i5.position.rms_settled, e5.position.rms_settled);
    for (const Metrics* x : {&i1, &i5}) EXPECT_LT(5.0 * chatter(*x), chatter(e1));
  }
}

// Test 4: the tight circle (radius 2 m at 2 m/s, mu_req 0.20 on all the weight; the caster
// carries 31 % of it), 12 s, errors after 8 s, well inside each regime: mu = 0.8, far above
// where any law loses the path, and mu = 0.2, far below. Measured RMS position error over the
// run / after settling [mm]:
//   mu = 0.8: kanayama 15.5 / 0.76, twisting 0.443 / 0.198, twisting-implicit 0.521 / 0.383,
//             qc3 0.536 / 0.396 (the same at mu = 0.5 and 0.45: the grip is never used up);
//   mu = 0.2: kanayama 3791 / 5309, twisting 5163 / 5962, twisting-implicit 4942 / 5332,
//             qc3 8016 / 9913.
// Kanayama's law lags the reference while it speeds up (5.7 cm at most); the sliding-mode laws
// do not. Where each law is lost is a threshold, measured by a sweep rather than tested here
// (README, "Friction sweeps": mu* = 0.325 twisting, 0.325 qc3, 0.331 kanayama).
TEST(ControllersMujoco, KanayamaLagsWhereTheSlidingModeLawsDoNotAndAllLoseThePathFarBelowMuStar) {
  const std::vector<std::string> types = {"kanayama", "twisting", "twisting-implicit", "qc3"};
  const double tol = 0.02;  // the scenario's metrics.tol_pos [m]
  std::map<std::string, Metrics> high, low;
  for (const std::string& type : types) {
    high[type] = run("tight-circle", type, {"mujoco.mu=0.8", "simulation.duration=12"});
    low[type] = run("tight-circle", type, {"mujoco.mu=0.2", "simulation.duration=12"});
    std::printf("%-17s RMS error over the run / after settling [mm]: mu 0.8: %.3g / %.3g; "
                "mu 0.2: %.4g / %.4g\n",
                type.c_str(), 1e3 * high[type].position.rms, 1e3 * high[type].position.rms_settled,
                1e3 * low[type].position.rms, 1e3 * low[type].position.rms_settled);
  }
  for (const std::string& type : types) {
    SCOPED_TRACE(type);
    EXPECT_LT(high[type].position.rms_settled, tol);   // every law holds the path at mu 0.8
    EXPECT_GT(low[type].position.rms_settled, 1.0);    // and none can at mu 0.2
  }
  for (const char* type : {"twisting", "twisting-implicit", "qc3"})
    EXPECT_GT(high["kanayama"].position.rms, 10.0 * high[type].position.rms) << type;
}

}  // namespace
}  // namespace skidpad

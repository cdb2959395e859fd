// The cascade tracker on the MuJoCo plant (issue 9's goals, well inside the measured regime):
// a 5 x 5 grid of starts on the paper's circle, the ice patch with traction control, the
// accuracy on the slalom and the slope, the chattering of its smooth inner laws, and traction
// control rescuing the paper's twisting law on the ice. Runs through the library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

struct Outcome {
  Metrics metrics;
  RunResult run;
};

Outcome run(const char* scenario, const std::string& type, std::vector<std::string> sets) {
  sets.push_back("controller.type=\"" + type + "\"");
  sets.push_back("simulation.plant=\"mujoco\"");
  const Scenario s =
      load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/" + scenario + ".toml", sets);
  RunResult r = simulate(s);
  EXPECT_EQ(r.status, RunStatus::ok) << type << ": " << r.failure;
  Metrics m = compute_metrics(r, s.metrics, s.controller.te);
  return {std::move(m), std::move(r)};
}

double peak_slip_ratio(const Metrics& m) {
  return std::max(m.plant.at("peak_slip_ratio_left"), m.plant.at("peak_slip_ratio_right"));
}

TEST(CascadeMujoco, ConvergesFromAGridOfStartsOnThePaperCircle) {
  // theta0 in [-pi/2, pi/2] x 5, lateral offset x0 in [-2, 2] m x 5, v_y(0) = 2 m/s, mu = 0.8.
  // Measured: 25 / 25 (also at mu = 0.3); the goal keeps >= 24.
  int ok = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double theta = -std::numbers::pi / 2 + i * std::numbers::pi / 4, x = -2.0 + j;
      const Outcome o = run("paper-circle", "cascade",
                            {"mujoco.mu=0.8", "initial.theta=" + std::to_string(theta),
                             "initial.x=" + std::to_string(x)});
      const bool good = o.metrics.position.rms_settled < 0.01 &&
                        o.metrics.errors.at("theta_err_rad").max_settled < 0.01;
      if (!good)
        std::printf("not converged from theta0 %.3f, x0 %.1f: RMS %.3g m\n", theta, x,
                    o.metrics.position.rms_settled);
      ok += good;
    }
  std::printf("cascade converges from %d of 25 starts\n", ok);
  EXPECT_GE(ok, 24);
}

TEST(CascadeMujoco, HoldsThroughTheIcePatchWithTractionControl) {
  // Measured: max position error 42 mm (on the patch), RMS after 12 s 0.19 mm, peak slip
  // ratio 0.091 (traction bound 0.1); twisting without traction: 2.0 m RMS, slip ratio 1.9.
  const Outcome o = run("ice-patch", "cascade", {});
  std::printf("ice patch: max %.4g m, RMS after settling %.3g m, peak slip ratio %.3g\n",
              o.metrics.position.max, o.metrics.position.rms_settled, peak_slip_ratio(o.metrics));
  EXPECT_LT(o.metrics.position.max, 0.055);
  EXPECT_LT(o.metrics.position.rms_settled, 0.002);
  EXPECT_LT(peak_slip_ratio(o.metrics), 0.3);
}

TEST(CascadeMujoco, TractionControlKeepsTwistingOnThePathOverTheIce) {
  // Measured: max 44.5 mm and slip ratio 0.091 with traction, 2.6 m and 1.9 without.
  const Outcome with = run("ice-patch", "twisting", {"mujoco.traction.enabled=true"});
  const Outcome without = run("ice-patch", "twisting", {});
  std::printf("twisting on the ice: max %.4g m with traction, %.4g m without\n",
              with.metrics.position.max, without.metrics.position.max);
  EXPECT_LT(with.metrics.position.max, 0.1);
  EXPECT_LT(peak_slip_ratio(with.metrics), 0.3);
  EXPECT_GT(without.metrics.position.max, 1.0);
  EXPECT_GT(peak_slip_ratio(without.metrics), 1.0);
}

TEST(CascadeMujoco, TractionControlKeepsQc3OnThePathOverTheIce) {
  // qc3's w~ integrator winds up while the wheels are held at the slip bound unless it takes
  // the plant's shortfall (conditional integration). Measured: max 43.8 mm, RMS after 12 s
  // 7.6 mm, slip ratio 0.091 with traction and anti-windup (2.2 m RMS, lost, without the
  // anti-windup); without traction qc3 tips over on the patch.
  const Outcome with = run("ice-patch", "qc3", {"mujoco.traction.enabled=true"});
  std::printf("qc3 on the ice with traction: max %.4g m, RMS after settling %.3g m\n",
              with.metrics.position.max, with.metrics.position.rms_settled);
  EXPECT_LT(with.metrics.position.max, 0.1);
  EXPECT_LT(with.metrics.position.rms_settled, 0.025);
  EXPECT_LT(peak_slip_ratio(with.metrics), 0.3);
}

TEST(CascadeMujoco, KeepsTheSlidingModesAccuracy) {
  // Measured RMS after settling: slalom 0.87 mm (twisting 0.78, Kanayama 17.2), slope
  // 0.26 mm (0.18, 1.05), paper circle at mu = 0.8 0.075 mm (twisting 0.43).
  const double slalom = run("slalom", "cascade", {}).metrics.position.rms_settled;
  const double slope = run("slope", "cascade", {}).metrics.position.rms_settled;
  const double circle = run("paper-circle", "cascade", {"mujoco.mu=0.8"}).metrics.position.rms_settled;
  const double twisting =
      run("paper-circle", "twisting", {"mujoco.mu=0.8"}).metrics.position.rms_settled;
  std::printf("RMS after settling: slalom %.3g, slope %.3g, circle %.3g (twisting %.3g) m\n",
              slalom, slope, circle, twisting);
  EXPECT_LT(slalom, 0.0015);
  EXPECT_LT(slope, 0.0005);
  EXPECT_LT(circle, 1.5 * twisting);
}

TEST(CascadeMujoco, SmoothInnerLawsChatterAFifthOfTwistings) {
  // Torque total variation on the MuJoCo circle, whole run: paper twisting 109 N m/s, cascade
  // with inner twisting-implicit 12.9, qc3 7.4 (factors 8.4 and 14.8).
  const double twisting = run("paper-circle", "twisting", {"mujoco.mu=0.8"})
                              .metrics.plant.at("torque_tv_rate_Nmps");
  for (const char* inner : {"twisting-implicit", "qc3"}) {
    const Outcome o = run("paper-circle", "cascade",
                          {"mujoco.mu=0.8", std::string("controller.cascade.inner=\"") + inner + "\""});
    const double tv = o.metrics.plant.at("torque_tv_rate_Nmps");
    std::printf("inner %s: torque TV %.4g N m/s, twisting's / it %.3g, RMS %.3g m\n", inner, tv,
                twisting / tv, o.metrics.position.rms_settled);
    EXPECT_LE(tv, twisting / 5) << inner;
    EXPECT_LT(o.metrics.position.rms_settled, 0.001) << inner;
  }
}

TEST(CascadeMujoco, MuPhysExceedsMuReqOnTheTightCircle) {
  // The caster carries 31 % of the weight and the outer wheel the turn's load: measured
  // mu_phys 0.32 against mu_req 0.205.
  const Outcome o = run("tight-circle", "cascade", {"simulation.duration=4"});
  ASSERT_TRUE(o.run.mu_phys);
  std::printf("tight circle: mu_req %.4g, mu_phys %.4g\n", o.run.mu_req, *o.run.mu_phys);
  EXPECT_GT(*o.run.mu_phys, 1.3 * o.run.mu_req);
  EXPECT_LT(*o.run.mu_phys, 1.0);
}

}  // namespace
}  // namespace skidpad

// Issue 10's goals: the EKF on the MuJoCo robot with the lab and field sensors. Each test
// prints what it measured; the bounds are the issue's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/estimation/chi_square.hpp"

namespace skidpad {
namespace {

Scenario scenario(const char* name, std::vector<std::string> sets) {
  return load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/" + name + ".toml", sets);
}

struct Outcome {
  RunResult run;
  Metrics m;
};

Outcome run(const Scenario& s) {
  Outcome o{simulate(s), {}};
  EXPECT_EQ(o.run.status, RunStatus::ok) << o.run.failure;
  o.m = compute_metrics(o.run, s.metrics, s.controller.te);
  return o;
}

// The paper circle on MuJoCo at mu 0.8 (30 s, settled after 20 s).
std::vector<std::string> paper_circle(std::vector<std::string> more) {
  std::vector<std::string> sets = {"simulation.plant=\"mujoco\"", "mujoco.mu=0.8",
                                   "simulation.duration=30", "metrics.settle_time=20"};
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

// Consistency: the run's mean NEES of (x, y, theta, v_x, v_y) lies in the two-sided 95%
// interval of chi-square with 5 degrees of freedom, on the paper circle and the tight circle.
TEST(EkfOnMujoco, NeesWithinTheChiSquareBand) {
  const double lo = chi_square_quantile(0.025, 5), hi = chi_square_quantile(0.975, 5);
  const Outcome paper = run(scenario("paper-circle", paper_circle({"sensors.profile=\"field\""})));
  const Outcome tight = run(scenario("tight-circle", {"sensors.profile=\"field\""}));
  for (const auto& [name, o] : {std::pair{"paper circle", &paper}, std::pair{"tight circle", &tight}}) {
    const double nees = o->m.estimation.at("nees_mean");
    std::printf("%s, field: mean NEES %.3g (band [%.3g, %.3g]), RMS position error %.3g m, "
                "heading %.3g rad, skid %.3g m/s\n",
                name, nees, lo, hi, o->m.estimation.at("rms_position_m"),
                o->m.estimation.at("rms_heading_rad"), o->m.estimation.at("rms_skid_mps"));
    EXPECT_GT(nees, lo) << name;
    EXPECT_LT(nees, hi) << name;
  }
}

// Tracking with real sensors: the paper circle at mu 0.8, truth RMS after settling, against
// the oracle's.
TEST(EkfOnMujoco, FieldAndLabTrackThePaperCircle) {
  const Outcome oracle = run(scenario("paper-circle", paper_circle({})));
  const Outcome field = run(scenario("paper-circle", paper_circle({"sensors.profile=\"field\""})));
  const Outcome lab = run(scenario("paper-circle", paper_circle({"sensors.profile=\"lab\""})));
  const double o = oracle.m.position.rms_settled, f = field.m.position.rms_settled,
               l = lab.m.position.rms_settled;
  std::printf("paper circle, mu 0.8, RMS after 20 s: oracle %.3g m, field %.3g m (%.0fx), "
              "lab %.3g m (%.1fx)\n", o, f, f / o, l, l / o);
  EXPECT_LE(f, 0.015);
  EXPECT_LE(l, 0.002);
}

// cascade's traction control on the field sensors: it reads the slip as the wheel observers'
// rim speeds minus the EKF's ground speed. Before the observers (1 ms count differences,
// steps of 0.54 m/s at the rim) the tight circle was lost (RMS 4.6 m; oracle 0.40 mm).
// The observers take the torque that makes a gripping wheel follow the body, the applied one
// once the seen slip leaves half the band. Measured: tight circle 4.3 mm (traction off 4.4),
// paper circle 4.2 mm, ice patch max 8.7 cm (without traction the field robot loses it: 5.0 m,
// tipped over); at mu 0.4 field 4.4 mm, lab 0.57 mm.
TEST(EkfOnMujoco, CascadeWithTractionOnFieldSensors) {
  const std::string cascade = "controller.type=\"cascade\"", field = "sensors.profile=\"field\"";
  const Outcome tight = run(scenario("tight-circle", {cascade, field}));
  const Outcome paper = run(scenario("paper-circle", paper_circle({cascade, field})));
  const Outcome ice = run(scenario("ice-patch", {cascade, field}));
  // Near the limit (mu 0.4, 1.2 mu*): with the free-wheel observer alone both were lost.
  const Outcome near_field = run(scenario("tight-circle", {cascade, field, "mujoco.mu=0.4"}));
  const Outcome near_lab =
      run(scenario("tight-circle", {cascade, "sensors.profile=\"lab\"", "mujoco.mu=0.4"}));
  double slip_ratio = 0.0;
  for (const char* side : {"peak_slip_ratio_left", "peak_slip_ratio_right"})
    slip_ratio = std::max(slip_ratio, ice.m.plant.at(side));
  std::printf("cascade, field: tight circle RMS after 8 s %.3g m, paper circle after 20 s %.3g "
              "m, ice patch max %.3g m, peak slip ratio %.3g\n",
              tight.m.position.rms_settled, paper.m.position.rms_settled, ice.m.position.max,
              slip_ratio);
  std::printf("cascade, tight circle at mu 0.4: field %.3g m, lab %.3g m\n",
              near_field.m.position.rms_settled, near_lab.m.position.rms_settled);
  EXPECT_LE(near_field.m.position.rms_settled, 0.02);
  EXPECT_LE(near_lab.m.position.rms_settled, 0.02);
  EXPECT_LE(tight.m.position.rms_settled, 0.02);
  EXPECT_LE(paper.m.position.rms_settled, 0.015);
  EXPECT_LE(ice.m.position.max, 0.2);
  EXPECT_LE(slip_ratio, 0.3);
}

// Dead reckoning (no fixes) on the tight circle; mu* = 0.325 for twisting (README). From above
// mu* nothing is to be seen: MuJoCo's contact skid stays linear up to mu* (peak lateral slip
// 0.019 m/s at mu 0.8, 0.021 at 0.34), model (6) follows it, and the drift is the gyro's
// heading error, the same at 1.05 mu* as at 0.8 (physics; README). Near mu* therefore means
// just below it: at 0.31 (0.95 mu*) the tyres saturate and the robot slides, a slip encoders
// and a gyro cannot see, and the dead-reckoned estimate drifts metres (measured: largest drift
// 2.4 m against 0.049 m at 0.8). Asserted: several times larger (5x); the runs lose the path
// (below mu* no controller holds it; at 0.8 the drift comes near the 5 cm ball), so their
// status is not asserted. Then fixes lost for 10 s at 1.05 mu* (0.34): once they are back, the
// estimation error returns within 3 sigma and stays.
TEST(EkfOnMujoco, DeadReckoningDriftsBelowTheLimitAndFixesBringItBack) {
  auto largest_drift = [](const char* mu) {
    const RunResult r = simulate(scenario("tight-circle", {"sensors.profile=\"field\"",
                                                           "sensors.fix_rate=0",
                                                           std::string("mujoco.mu=") + mu}));
    const std::vector<double> e = r.log.column("est_err_pos_m");
    return *std::max_element(e.begin(), e.end());
  };
  const double high = largest_drift("0.8"), near = largest_drift("0.31");
  std::printf("tight circle, field, no fixes: largest estimation drift in 20 s at mu 0.8 %.4g m, "
              "at mu 0.31 (0.95 mu*) %.4g m (ratio %.1f)\n", high, near, near / high);
  EXPECT_GT(near, 5.0 * high);

  const Outcome o = run(scenario("tight-circle", {"sensors.profile=\"field\"", "mujoco.mu=0.34",
                                                  "sensors.dropouts=[{start=8.0,duration=10.0}]"}));
  const RunLog& log = o.run.log;
  const std::vector<double> t = log.column("t_s"), ex = log.column("est_err_x_m"),
                            ey = log.column("est_err_y_m"), sx = log.column("sd_x_m"),
                            sy = log.column("sd_y_m"), e = log.column("est_err_pos_m");
  double worst = 0.0, at_end_of_dropout = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < 18.0) at_end_of_dropout = e[k];
    if (t[k] >= 19.5) worst = std::max({worst, std::abs(ex[k]) / sx[k], std::abs(ey[k]) / sy[k]});
  }
  std::printf("fixes lost 8-18 s at mu 0.34: estimation error at 18 s %.3g m; worst |error| / "
              "sigma from 19.5 s %.2f\n", at_end_of_dropout, worst);
  EXPECT_LE(worst, 3.0);
}

// Below mu* (0.315, 0.97 mu*: inside the drift regime; at 0.31 even the oracle's robot tips
// over) fixes lost 3-10 s while the robot slides: the dead-reckoned estimate is 1.2 m off when
// they come back, every fix fails the gate, and without a gate reset (estimator.reset_after =
// 0, the filter before it) it never comes back (its covariance says it is right). With it,
// after 1 s of gated fixes the position restarts from the fix, the filter takes the tyres to
// slide (v_x a random walk), the error returns within 3 sigma and the fixes are used again.
// It does not stay within 3 sigma all the time: with a right estimate the law drives the robot
// like the oracle's, sliding at 1-3 m/s, which this planar filter on these sensors does not
// follow consistently (the fraction within 3 sigma and the NEES are printed; README).
TEST(EkfOnMujoco, GateResetBringsTheEstimateBackBelowTheLimit) {
  struct Back {
    double drift = 0.0, best = 1e9, fused = 0.0, within = 0.0, nees = 0.0;  // after the return
  };
  auto back = [](const char* reset_after) {
    const Outcome o = run(scenario("tight-circle", {"sensors.profile=\"field\"", "mujoco.mu=0.315",
                                                    "sensors.dropouts=[{start=3.0,duration=7.0}]",
                                                    std::string("estimator.reset_after=") + reset_after}));
    const RunLog& log = o.run.log;
    const std::vector<double> t = log.column("t_s"), ex = log.column("est_err_x_m"),
                              ey = log.column("est_err_y_m"), sx = log.column("sd_x_m"),
                              sy = log.column("sd_y_m"), e = log.column("est_err_pos_m"),
                              nees = log.column("nees"), fused = log.column("fixes_fused"),
                              gated = log.column("fixes_gated");
    Back b;
    std::size_t at_return = 0;
    std::vector<double> late;
    int n = 0, in = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < 10.0) {
        b.drift = e[k], at_return = k;
        continue;
      }
      const double r = std::max(std::abs(ex[k]) / sx[k], std::abs(ey[k]) / sy[k]);
      if (t[k] < 12.0) b.best = std::min(b.best, r);
      if (t[k] >= 12.0) ++n, in += r <= 3.0, late.push_back(nees[k]);
    }
    const double f = fused.back() - fused[at_return], g = gated.back() - gated[at_return];
    b.fused = f / (f + g);
    b.within = static_cast<double>(in) / n;
    std::nth_element(late.begin(), late.begin() + late.size() / 2, late.end());
    b.nees = late[late.size() / 2];
    return b;
  };
  const Back on = back("1"), off = back("0");
  for (const auto& [name, b] : {std::pair{"gate reset after 1 s", &on}, std::pair{"no gate reset", &off}})
    std::printf("mu 0.315, fixes lost 3-10 s, %s: drift at 10 s %.3g m; best |error| / sigma "
                "10-12 s %.3g; fixes fused after 10 s %.0f%%; from 12 s within 3 sigma %.0f%% "
                "of samples, median NEES %.3g\n",
                name, b->drift, b->best, 100.0 * b->fused, 100.0 * b->within, b->nees);
  EXPECT_GT(on.drift, 0.5);  // the fixes come back to a drifted estimate
  EXPECT_LE(on.best, 3.0);
  EXPECT_GE(on.fused, 0.2);  // the fixes are used again (28-79% over mu 0.31-0.32)
  EXPECT_GT(off.best, 3.0);  // without the reset it does not come back
  EXPECT_EQ(off.fused, 0.0);
}

// Fixes lost for 3 s on the tight circle at mu 0.8: the path is kept (truth error <= 5 cm)
// and, once fixes are back, the estimation error returns within 3 sigma.
TEST(EkfOnMujoco, DropoutKeepsThePathAndRecovers) {
  const Outcome o = run(scenario("tight-circle", {"sensors.profile=\"field\"",
                                                  "sensors.dropouts=[{start=8.0,duration=3.0}]"}));
  const RunLog& log = o.run.log;
  const std::vector<double> t = log.column("t_s"), ex = log.column("est_err_x_m"),
                            ey = log.column("est_err_y_m"), sx = log.column("sd_x_m"),
                            sy = log.column("sd_y_m"), pos = log.column("x_err_m"),
                            pos_y = log.column("y_err_m");
  double worst_path = 0.0, worst_in_dropout = 0.0, worst_sigma_after = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= 8.0) worst_path = std::max(worst_path, std::hypot(pos[k], pos_y[k]));
    if (t[k] >= 8.0 && t[k] < 11.0) worst_in_dropout = std::max(worst_in_dropout, std::hypot(ex[k], ey[k]));
    if (t[k] >= 12.0)
      worst_sigma_after = std::max({worst_sigma_after, std::abs(ex[k]) / sx[k], std::abs(ey[k]) / sy[k]});
  }
  std::printf("tight circle, field, fixes lost 8-11 s: max truth error %.3g m, max estimation "
              "error in the dropout %.3g m, worst |error| / sigma from 12 s %.2f\n",
              worst_path, worst_in_dropout, worst_sigma_after);
  EXPECT_LE(worst_path, 0.05);
  EXPECT_LE(worst_sigma_after, 3.0);
}

// The skid estimate on the tight circle at 1.1 mu* (mu* 0.325 for twisting): RMS error after
// settling <= 20% of the peak skid.
TEST(EkfOnMujoco, SkidEstimateNearTheLimit) {
  const Outcome o = run(scenario("tight-circle", {"sensors.profile=\"field\"", "mujoco.mu=0.36"}));
  const double rms = o.m.estimation.at("rms_skid_settled_mps");
  const double peak = o.m.plant.at("peak_slip_lat_mps");
  std::printf("tight circle at mu 0.36, field: skid RMS error after 8 s %.3g m/s, peak skid "
              "%.3g m/s (%.0f%%)\n", rms, peak, 100.0 * rms / peak);
  EXPECT_LE(rms, 0.2 * peak);
}

// The same seed gives the same log; another seed another.
TEST(EkfOnMujoco, SeededAndDeterministic) {
  auto log = [](const char* seed) {
    return simulate(scenario("paper-circle", paper_circle({"sensors.profile=\"field\"",
                                                           "simulation.duration=3",
                                                           std::string("sensors.seed=") + seed})))
        .log;
  };
  const RunLog a = log("5"), b = log("5"), c = log("6");
  ASSERT_EQ(a.rows(), b.rows());
  const int col = a.index("est_x_m");
  bool same = true, differs = false;
  for (std::size_t r = 0; r < a.rows(); ++r)
    for (std::size_t k = 0; k < a.columns().size(); ++k) {
      same = same && a.at(r, k) == b.at(r, k);
      differs = differs || a.at(r, static_cast<std::size_t>(col)) != c.at(r, static_cast<std::size_t>(col));
    }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

// Model error: with the controller's and torque map's mass +20% and wheel radius -2%, the
// sliding-mode laws keep the paper circle within 2x their nominal error (Kanayama printed).
TEST(EkfOnMujoco, NominalMismatchKeepsTheSlidingModeLawsWithinTwiceTheirError) {
  for (const char* law : {"twisting", "qc3", "kanayama"}) {
    const std::string type = std::string("controller.type=\"") + law + "\"";
    const double nominal = run(scenario("paper-circle", paper_circle({type}))).m.position.rms_settled;
    const double wrong = run(scenario("paper-circle", paper_circle({type, "nominal.mass=1.2",
                                                                     "nominal.wheel_radius=0.98"})))
                             .m.position.rms_settled;
    std::printf("%s, paper circle on MuJoCo: RMS after 20 s nominal %.3g m, mass +20%% and wheel "
                "radius -2%% %.3g m (%.2fx)\n", law, nominal, wrong, wrong / nominal);
    if (std::string(law) != "kanayama") {
      EXPECT_LE(wrong, 2.0 * nominal) << law;
    }
  }
}

}  // namespace
}  // namespace skidpad
